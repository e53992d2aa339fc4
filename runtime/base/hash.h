#pragma once
// Content hashes for memoization and the disk cache: stable across runs and machines.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace mgr {

// 64-bit FNV-1a. Not cryptographic: it only has to tell changed content from unchanged.
class Hasher {
public:
    Hasher& add(std::string_view bytes);
    Hasher& add(std::uint64_t value);
    std::uint64_t value() const { return state_; }

private:
    std::uint64_t state_ = 14695981039346656037ull;
};

std::string hashHex(std::uint64_t hash);

// What identifies a file's content cheaply: its path, size and modification time, and those of
// its companions by name (a detached data file, a sidecar: "ct.*", "cube-*"). For a folder (a
// DICOM series) the same for every regular file inside it, in name order.
std::uint64_t fileStamp(const std::filesystem::path& path);

}  // namespace mgr
