#include "runtime/base/limits.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>

#include "runtime/base/text.h"
#include "runtime/engine/scene_error.h"

namespace mgr {

namespace fs = std::filesystem;

namespace {
std::atomic<std::uint64_t> chosenBudget{0};

std::uint64_t defaultBudget()
{
    if (const char* env = std::getenv("MGR_MAX_MEMORY"))
        if (const auto bytes = parseByteSize(env); bytes && *bytes > 0) return *bytes;
    const std::uint64_t cap = 16ull << 30;
    const long pages = sysconf(_SC_PHYS_PAGES);
    const long pageSize = sysconf(_SC_PAGE_SIZE);
    if (pages <= 0 || pageSize <= 0) return cap;
    return std::min(cap, static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(pageSize) / 2);
}
}  // namespace

std::uint64_t memoryBudget()
{
    const std::uint64_t chosen = chosenBudget.load();
    return chosen > 0 ? chosen : defaultBudget();
}

void setMemoryBudget(std::uint64_t bytes) { chosenBudget.store(bytes); }

std::optional<std::uint64_t> parseByteSize(std::string_view text)
{
    text = trim(text);
    size_t end = 0;
    while (end < text.size() && (std::isdigit(static_cast<unsigned char>(text[end])) || text[end] == '.')) ++end;
    const std::string number(text.substr(0, end));
    if (!isDecimal(number)) return std::nullopt;
    std::string unit(trim(text.substr(end)));
    for (auto& c : unit) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    long double scale = 1;
    if (unit == "K" || unit == "KB" || unit == "KIB") scale = 1024.0L;
    else if (unit == "M" || unit == "MB" || unit == "MIB") scale = 1024.0L * 1024;
    else if (unit == "G" || unit == "GB" || unit == "GIB") scale = 1024.0L * 1024 * 1024;
    else if (unit == "T" || unit == "TB" || unit == "TIB") scale = 1024.0L * 1024 * 1024 * 1024;
    else if (!unit.empty() && unit != "B") return std::nullopt;
    const long double bytes = std::strtold(number.c_str(), nullptr) * scale;
    if (!(bytes >= 0) || bytes > 1e18L) return std::nullopt;
    return static_cast<std::uint64_t>(bytes);
}

void checkBudget(const std::string& what, const std::string& shape, long double bytes)
{
    const std::uint64_t budget = memoryBudget();
    if (!(bytes <= static_cast<long double>(budget)))
        throw IoError(what + ": " + shape + " would need " + formatBytes(static_cast<double>(bytes)) +
                      ", more than the memory budget of " + formatBytes(static_cast<double>(budget)) +
                      " (--max-memory, MGR_MAX_MEMORY)");
}

void checkRegularFile(const fs::path& file, std::uint64_t maxBytes)
{
    std::error_code ec;
    const fs::file_status status = fs::status(file, ec);
    if (ec || !fs::exists(status)) throw IoError("'" + file.string() + "': no such file");
    if (fs::is_directory(status)) throw IoError("'" + file.string() + "': is a folder, not a file");
    if (!fs::is_regular_file(status))
        throw IoError("'" + file.string() + "': not a regular file (a device, FIFO or socket)");
    const std::uint64_t size = fs::file_size(file, ec);
    if (ec) throw IoError("'" + file.string() + "': cannot read (" + ec.message() + ")");
    if (size > maxBytes)
        throw IoError("'" + file.string() + "': " + formatBytes(static_cast<double>(size)) + ", more than the " +
                      formatBytes(static_cast<double>(maxBytes)) + " MGR reads from a file of this kind");
}

long residentKib()
{
    std::ifstream in("/proc/self/status");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
    return 0;
}

}  // namespace mgr
