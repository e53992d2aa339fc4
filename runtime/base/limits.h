#pragma once
// Resource limits on what a file may make MGR do (docs/hardening.md). Every buffer sized by a
// file's header (a volume, an image, a mesh) is checked against the memory budget before it is
// allocated, and every file MGR reads whole is a regular file of a bounded size.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace mgr {

// The most bytes one buffer made from a file may take: setMemoryBudget (the CLI's
// --max-memory), else $MGR_MAX_MEMORY, else half the physical memory, at most 16 GiB.
std::uint64_t memoryBudget();
void setMemoryBudget(std::uint64_t bytes);  // 0: back to the default

// "512M", "2G", "1.5GiB", "100000" (bytes): the count of bytes, or nullopt.
std::optional<std::uint64_t> parseByteSize(std::string_view text);

// Throws IoError "<what>: <shape> would need N, more than the memory budget of M" when `bytes`
// (a long double: the product of a header's counts may overflow 64 bits) is over the budget.
void checkBudget(const std::string& what, const std::string& shape, long double bytes);

// Throws IoError naming `file` unless it is a regular file (a link to one is fine) of at most
// `maxBytes`: a folder, FIFO, socket or device (/dev/zero) would block a read or never end it.
void checkRegularFile(const std::filesystem::path& file, std::uint64_t maxBytes);

// Text files MGR reads whole (scenes, fragments, tables, scripts, BYU): at most this much.
constexpr std::uint64_t kMaxTextFileBytes = 256ull << 20;

// This process's resident memory now (VmRSS), in KiB; 0 where /proc is absent.
long residentKib();

}  // namespace mgr
