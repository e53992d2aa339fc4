#pragma once
// Small string helpers shared by error messages.
#include <string>
#include <string_view>
#include <vector>

namespace mgr {

// Levenshtein distance, for "did you mean" suggestions.
int editDistance(std::string_view a, std::string_view b);

// The closest candidate within a distance that scales with the word's length, or "".
std::string closestMatch(std::string_view word, const std::vector<std::string>& candidates);

// " (did you mean 'x'?)" or "" when nothing is close.
std::string didYouMean(std::string_view word, const std::vector<std::string>& candidates);

std::string join(const std::vector<std::string>& parts, std::string_view separator);

std::vector<std::string> split(std::string_view text, char separator);

// The 1-based line of `text` that byte `offset` is on.
int lineOf(std::string_view text, std::size_t offset);

// Matchers for user text, written as loops: libstdc++'s std::regex recurses once per
// character and overflows the stack on long input, so MGR does not use it.
bool isInteger(std::string_view s);     // [-+]?[0-9]+
bool isHexInteger(std::string_view s);  // 0x[0-9a-fA-F]+
bool isDecimal(std::string_view s);     // [-+]?(.[0-9]+|[0-9]+(.[0-9]*)?)([eE][-+]?[0-9]+)?
bool isIdentifier(std::string_view s);  // [a-z_][a-z0-9_]*
bool isWord(std::string_view s);        // [A-Za-z0-9_]+
bool isUtf8(std::string_view s);        // well-formed UTF-8: no stray, overlong or surrogate sequences

// `s` without leading and trailing white space, and every run of white space inside as one ' '.
std::string collapseSpace(std::string_view s);
std::string lowerCase(std::string_view s);  // ASCII letters only
std::string_view trim(std::string_view s);

// Human-readable byte count: "12.5 MiB".
std::string formatBytes(double bytes);
// A number as a person writes it: "40", "2.5", "1e-06" (at most 6 significant digits).
std::string formatNumber(double value);

}  // namespace mgr
