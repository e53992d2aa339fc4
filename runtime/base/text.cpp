#include "runtime/base/text.h"

#include <sstream>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>

namespace mgr {

int editDistance(std::string_view a, std::string_view b)
{
    // Optimal string alignment: insertions, deletions, substitutions and adjacent transpositions
    // ("widht" -> "width" is one edit) each cost 1.
    const size_t n = a.size(), m = b.size();
    std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1));
    for (size_t i = 0; i <= n; ++i) d[i][0] = static_cast<int>(i);
    for (size_t j = 0; j <= m; ++j) d[0][j] = static_cast<int>(j);
    for (size_t i = 1; i <= n; ++i)
        for (size_t j = 1; j <= m; ++j) {
            const int cost = a[i - 1] == b[j - 1] ? 0 : 1;
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    return d[n][m];
}

std::string closestMatch(std::string_view word, const std::vector<std::string>& candidates)
{
    // One edit per three characters, at least one: "widht" -> "width", not "x" -> "y".
    const int limit = std::max(1, static_cast<int>(word.size()) / 3);
    std::string best;
    int bestDistance = limit + 1;
    for (const std::string& candidate : candidates) {
        const int d = editDistance(word, candidate);
        if (d < bestDistance) {
            bestDistance = d;
            best = candidate;
        }
    }
    return best;
}

std::string didYouMean(std::string_view word, const std::vector<std::string>& candidates)
{
    const std::string best = closestMatch(word, candidates);
    return best.empty() ? std::string() : " (did you mean '" + best + "'?)";
}

std::string join(const std::vector<std::string>& parts, std::string_view separator)
{
    std::string out;
    for (size_t i = 0; i < parts.size(); ++i) {
        if (i) out += separator;
        out += parts[i];
    }
    return out;
}

std::vector<std::string> split(std::string_view text, char separator)
{
    std::vector<std::string> parts;
    size_t start = 0;
    while (true) {
        const size_t end = text.find(separator, start);
        parts.emplace_back(text.substr(start, end - start));
        if (end == std::string_view::npos) break;
        start = end + 1;
    }
    return parts;
}

std::string formatBytes(double bytes)
{
    const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB"};
    int unit = 0;
    while (bytes >= 1024.0 && unit < 4) {
        bytes /= 1024.0;
        ++unit;
    }
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, unit == 0 ? "%.0f %s" : "%.1f %s", bytes, units[unit]);
    return buffer;
}

int lineOf(std::string_view text, std::size_t offset)
{
    offset = std::min(offset, text.size());
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

namespace {
bool digit(char c) { return c >= '0' && c <= '9'; }
bool hexDigit(char c) { return digit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'); }
bool space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

// The count of digits at s[at...].
size_t digits(std::string_view s, size_t at)
{
    size_t n = 0;
    while (at + n < s.size() && digit(s[at + n])) ++n;
    return n;
}
}  // namespace

bool isInteger(std::string_view s)
{
    const size_t sign = !s.empty() && (s[0] == '-' || s[0] == '+');
    return s.size() > sign && digits(s, sign) == s.size() - sign;
}

bool isHexInteger(std::string_view s)
{
    return s.size() > 2 && s[0] == '0' && s[1] == 'x' && std::all_of(s.begin() + 2, s.end(), hexDigit);
}

bool isDecimal(std::string_view s)
{
    size_t at = !s.empty() && (s[0] == '-' || s[0] == '+');
    const size_t whole = digits(s, at);
    at += whole;
    size_t fraction = 0;
    if (at < s.size() && s[at] == '.') {
        fraction = digits(s, at + 1);
        at += 1 + fraction;
    }
    if (whole == 0 && fraction == 0) return false;
    if (at < s.size() && (s[at] == 'e' || s[at] == 'E')) {
        ++at;
        if (at < s.size() && (s[at] == '-' || s[at] == '+')) ++at;
        const size_t exponent = digits(s, at);
        if (exponent == 0) return false;
        at += exponent;
    }
    return at == s.size();
}

bool isIdentifier(std::string_view s)
{
    auto lower = [](char c) { return (c >= 'a' && c <= 'z') || c == '_'; };
    return !s.empty() && lower(s[0]) && std::all_of(s.begin(), s.end(), [&](char c) { return lower(c) || digit(c); });
}

bool isWord(std::string_view s)
{
    return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
        return digit(c) || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
    });
}

bool isUtf8(std::string_view s)
{
    for (size_t i = 0; i < s.size();) {
        const auto c = static_cast<unsigned char>(s[i]);
        const size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
        if (n == 0 || i + n > s.size()) return false;
        std::uint32_t code = n == 1 ? c : c & (0x7fu >> n);
        for (size_t k = 1; k < n; ++k) {
            const auto next = static_cast<unsigned char>(s[i + k]);
            if ((next >> 6) != 0x2) return false;
            code = (code << 6) | (next & 0x3fu);
        }
        static const std::uint32_t least[] = {0, 0, 0x80, 0x800, 0x10000};
        if (code < least[n] || code > 0x10ffff || (code >= 0xd800 && code <= 0xdfff)) return false;
        i += n;
    }
    return true;
}

std::string_view trim(std::string_view s)
{
    while (!s.empty() && space(s.front())) s.remove_prefix(1);
    while (!s.empty() && space(s.back())) s.remove_suffix(1);
    return s;
}

std::string collapseSpace(std::string_view s)
{
    std::string out;
    bool gap = false;
    for (const char c : trim(s)) {
        if (space(c)) {
            gap = true;
            continue;
        }
        if (gap) out += ' ';
        gap = false;
        out += c;
    }
    return out;
}

std::string formatNumber(double value)
{
    std::ostringstream out;
    out << value;  // the default stream format: %g with 6 digits
    return out.str();
}

std::string lowerCase(std::string_view s)
{
    std::string out(s);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

}  // namespace mgr
