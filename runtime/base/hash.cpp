#include "runtime/base/hash.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <vector>

namespace mgr {

namespace fs = std::filesystem;

Hasher& Hasher::add(std::string_view bytes)
{
    for (unsigned char c : bytes) {
        state_ ^= c;
        state_ *= 1099511628211ull;
    }
    // Length-terminate so that ("ab","c") and ("a","bc") differ.
    return add(static_cast<std::uint64_t>(bytes.size()));
}

Hasher& Hasher::add(std::uint64_t value)
{
    for (int i = 0; i < 8; ++i) {
        state_ ^= (value >> (8 * i)) & 0xffu;
        state_ *= 1099511628211ull;
    }
    return *this;
}

std::string hashHex(std::uint64_t hash)
{
    char buffer[17];
    std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(hash));
    return buffer;
}

namespace {
void addFile(Hasher& h, const fs::path& path)
{
    std::error_code ec;
    h.add(path.string());
    const auto size = fs::file_size(path, ec);
    h.add(ec ? ~0ull : static_cast<std::uint64_t>(size));
    const auto time = fs::last_write_time(path, ec);
    h.add(ec ? 0ull : static_cast<std::uint64_t>(time.time_since_epoch().count()));
    // Small files (GLSL, tables, sidecars) by content too: two saves within one tick of the
    // file system's clock that keep the size would otherwise look the same.
    if (!ec && size <= 64 * 1024) {
        std::ifstream in(path, std::ios::binary);
        std::string bytes(static_cast<size_t>(size), '\0');
        if (in.read(bytes.data(), static_cast<std::streamsize>(size))) h.add(bytes);
    }
}
}  // namespace

// Files that belong with `path` by name: "ct.raw.gz" beside "ct.nhdr", "cube-uvt.byu" beside
// "cube.byu". Stamping them too means editing a detached data file or a sidecar re-evaluates
// the node; a neighbour that only shares the name costs a needless evaluation, never a stale one.
std::vector<fs::path> companions(const fs::path& path)
{
    std::vector<fs::path> out;
    const std::string name = path.filename().string();
    const std::string stem = name.substr(0, name.find('.'));
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(path.parent_path().empty() ? fs::path(".") : path.parent_path(), ec)) {
        const std::string other = entry.path().filename().string();
        if (other == name || !entry.is_regular_file(ec)) continue;
        if (other.rfind(stem + ".", 0) == 0 || other.rfind(stem + "-", 0) == 0) out.push_back(entry.path());
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::uint64_t fileStamp(const fs::path& path)
{
    Hasher h;
    std::error_code ec;
    if (!fs::is_directory(path, ec)) {
        addFile(h, path);
        for (const auto& other : companions(path)) addFile(h, other);
        return h.value();
    }
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(path, ec))
        if (entry.is_regular_file()) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    for (const auto& file : files) addFile(h, file);
    return h.value();
}

}  // namespace mgr
