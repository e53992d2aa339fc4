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

// Human-readable byte count: "12.5 MiB".
std::string formatBytes(double bytes);

}  // namespace mgr
