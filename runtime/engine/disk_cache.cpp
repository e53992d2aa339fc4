#include "runtime/engine/disk_cache.h"

#include <cstdlib>
#include <cstring>
#include <fstream>

#include "runtime/base/hash.h"
#include "runtime/base/paths.h"
#include "runtime/engine/scene_error.h"
#include "runtime/engine/value_type.h"

namespace mgr {

namespace fs = std::filesystem;

namespace {
// Bumped whenever the layout below changes; old files are then ignored. A value type's own
// record carries no version: a change to one is a change of this magic.
constexpr char kMagic[] = "MGRCACHE5\n";
}  // namespace

fs::path defaultCacheDir()
{
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return fs::path(xdg) / "mgr";
    if (const char* home = std::getenv("HOME"); home && *home) return fs::path(home) / ".cache" / "mgr";
    return fs::temp_directory_path() / "mgr-cache";
}

DiskCache::DiskCache(fs::path dir) : dir_(std::move(dir)) {}

fs::path DiskCache::fileFor(std::uint64_t hash) const { return dir_ / (hashHex(hash) + ".mgrc"); }

// The file: magic, output count, then per output its port name, its type name and the type's record.
std::optional<Outputs> DiskCache::load(std::uint64_t hash) const
{
    std::ifstream in(fileFor(hash), std::ios::binary);
    if (!in) return std::nullopt;
    try {
        char magic[sizeof kMagic - 1];
        in.read(magic, sizeof magic);
        if (!in || std::memcmp(magic, kMagic, sizeof magic) != 0) return std::nullopt;
        Outputs outputs;
        const auto count = codec::get<std::uint32_t>(in);
        for (std::uint32_t i = 0; i < count; ++i) {
            const std::string name = codec::getString(in);
            const ValueTypeDef* def = ValueTypeRegistry::instance().find(codec::getString(in));
            if (!def || !def->codec) return std::nullopt;
            outputs[name] = def->codec->read(in);
        }
        return outputs;
    } catch (const IoError&) {
        return std::nullopt;  // a damaged cache entry is recomputed, never trusted
    }
}

bool DiskCache::store(std::uint64_t hash, const Outputs& outputs) const
{
    for (const auto& [name, value] : outputs)
        if (!valueType(value->type()).codec) return false;
    std::error_code ec;
    fs::create_directories(dir_, ec);
    try {
        writeFileAtomically(fileFor(hash), [&](std::ostream& out) {
            out.write(kMagic, sizeof kMagic - 1);
            codec::put<std::uint32_t>(out, static_cast<std::uint32_t>(outputs.size()));
            for (const auto& [name, value] : outputs) {
                codec::putString(out, name);
                codec::putString(out, value->type().name());
                valueType(value->type()).codec->write(out, *value);
            }
        });
    } catch (const IoError&) {
        return false;  // a cache that cannot be written only costs time
    }
    return true;
}

}  // namespace mgr
