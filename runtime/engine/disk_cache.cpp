#include "runtime/engine/disk_cache.h"

#include <cstdlib>
#include <cstring>
#include <fstream>

#include "runtime/base/hash.h"
#include "runtime/base/paths.h"
#include "runtime/engine/scene_error.h"
#include "runtime/model/catalog.h"
#include "runtime/model/volume.h"

namespace mgr {

namespace fs = std::filesystem;

namespace {

// Bumped whenever the layout below changes; old files are then ignored.
constexpr char kMagic[] = "MGRCACHE3\n";

enum Kind : std::uint8_t { kVolume = 0, kLabels = 1, kImage = 2, kCatalog = 3 };

template <class T> void put(std::ostream& out, const T& v) { out.write(reinterpret_cast<const char*>(&v), sizeof v); }

void putString(std::ostream& out, const std::string& s)
{
    put<std::uint32_t>(out, static_cast<std::uint32_t>(s.size()));
    out.write(s.data(), static_cast<std::streamsize>(s.size()));
}

template <class T> T get(std::istream& in)
{
    T v{};
    in.read(reinterpret_cast<char*>(&v), sizeof v);
    if (!in) throw IoError("truncated cache file");
    return v;
}

std::string getString(std::istream& in)
{
    const auto n = get<std::uint32_t>(in);
    if (n > (1u << 20)) throw IoError("corrupt cache file");
    std::string s(n, '\0');
    in.read(s.data(), n);
    if (!in) throw IoError("truncated cache file");
    return s;
}

void putVolume(std::ostream& out, const Volume& v)
{
    put(out, v.geometry.size);
    put(out, v.geometry.origin);
    put(out, v.geometry.spacing);
    put(out, v.geometry.direction);
    put<std::int32_t>(out, v.components);
    put<std::uint8_t>(out, static_cast<std::uint8_t>(v.scalar));
    putString(out, v.units);
    put<std::uint8_t>(out, v.window ? 1 : 0);
    if (v.window) put(out, *v.window);
    put<std::uint32_t>(out, static_cast<std::uint32_t>(v.range.size()));
    for (const auto& r : v.range) put(out, r);
    put<std::uint64_t>(out, v.data.size());
    out.write(reinterpret_cast<const char*>(v.data.data()), static_cast<std::streamsize>(v.data.size()));
}

void getVolume(std::istream& in, Volume& v)
{
    v.geometry.size = get<glm::ivec3>(in);
    v.geometry.origin = get<glm::dvec3>(in);
    v.geometry.spacing = get<glm::dvec3>(in);
    v.geometry.direction = get<glm::dmat3>(in);
    v.components = get<std::int32_t>(in);
    v.scalar = static_cast<ScalarType>(get<std::uint8_t>(in));
    v.units = getString(in);
    if (get<std::uint8_t>(in)) v.window = get<Window>(in);
    v.range.resize(get<std::uint32_t>(in));
    for (auto& r : v.range) r = get<ValueRange>(in);
    const auto bytes = get<std::uint64_t>(in);
    checkVolumeSize(v.geometry.size, v.components, v.scalar, "cache file");
    if (bytes != v.voxelCount() * static_cast<std::size_t>(v.components) * scalarSize(v.scalar))
        throw IoError("corrupt cache file");
    v.data.resize(bytes);
    in.read(reinterpret_cast<char*>(v.data.data()), static_cast<std::streamsize>(bytes));
    if (!in) throw IoError("truncated cache file");
}

void putTable(std::ostream& out, const LabelTable& table)
{
    put<std::uint32_t>(out, static_cast<std::uint32_t>(table.entries.size()));
    for (const auto& e : table.entries) {
        put<std::int32_t>(out, e.value);
        putString(out, e.name);
        put(out, e.color);
        put<std::uint8_t>(out, e.code ? 1 : 0);
        put<std::int32_t>(out, e.code.value_or(0));
    }
}

void getTable(std::istream& in, LabelTable& table)
{
    table.entries.resize(get<std::uint32_t>(in));
    for (auto& e : table.entries) {
        e.value = get<std::int32_t>(in);
        e.name = getString(in);
        e.color = get<glm::vec4>(in);
        const bool hasCode = get<std::uint8_t>(in);
        const auto code = get<std::int32_t>(in);
        if (hasCode) e.code = code;
    }
}

void putImage(std::ostream& out, const Image2D& image)
{
    put<std::int32_t>(out, image.width);
    put<std::int32_t>(out, image.height);
    put<std::int32_t>(out, image.channels);
    put<std::uint8_t>(out, static_cast<std::uint8_t>(image.scalar));
    put<std::uint8_t>(out, image.domain ? 1 : 0);
    if (image.domain) put(out, *image.domain);
    put<std::uint64_t>(out, image.data.size());
    out.write(reinterpret_cast<const char*>(image.data.data()), static_cast<std::streamsize>(image.data.size()));
}

void getImage(std::istream& in, Image2D& image)
{
    image.width = get<std::int32_t>(in);
    image.height = get<std::int32_t>(in);
    image.channels = get<std::int32_t>(in);
    image.scalar = static_cast<ScalarType>(get<std::uint8_t>(in));
    if (get<std::uint8_t>(in)) image.domain = get<ValueRange>(in);
    checkVolumeSize({image.width, image.height, 1}, image.channels, image.scalar, "cache file");
    const auto bytes = get<std::uint64_t>(in);
    if (bytes != static_cast<std::uint64_t>(image.width) * image.height * image.channels * scalarSize(image.scalar))
        throw IoError("corrupt cache file");
    image.data.resize(bytes);
    in.read(reinterpret_cast<char*>(image.data.data()), static_cast<std::streamsize>(bytes));
    if (!in) throw IoError("truncated cache file");
}

// A catalog's own record is its table; its maps are the node's other outputs, stored beside it.
void putCatalog(std::ostream& out, const Catalog& c)
{
    put<std::int32_t>(out, c.u2xSize);
    put<std::uint32_t>(out, static_cast<std::uint32_t>(c.table.size()));
    for (const auto& o : c.table) {
        put<std::int32_t>(out, o.id);
        putString(out, o.name);
        put<std::uint8_t>(out, static_cast<std::uint8_t>(o.kind));
        put<std::int32_t>(out, o.u2xColumn);
        put(out, o.color);
    }
}

void getCatalog(std::istream& in, Catalog& c)
{
    c.u2xSize = get<std::int32_t>(in);
    c.table.resize(get<std::uint32_t>(in));
    for (auto& o : c.table) {
        o.id = get<std::int32_t>(in);
        o.name = getString(in);
        o.kind = static_cast<MedialKind>(get<std::uint8_t>(in));
        o.u2xColumn = get<std::int32_t>(in);
        o.color = get<glm::vec4>(in);
    }
}

Kind kindOf(const PortValue& v)
{
    if (dynamic_cast<const Catalog*>(&v)) return kCatalog;
    if (dynamic_cast<const Labels*>(&v)) return kLabels;
    if (dynamic_cast<const Volume*>(&v)) return kVolume;
    return kImage;
}

bool storable(const PortValue& v)
{
    return dynamic_cast<const Volume*>(&v) || dynamic_cast<const Image2D*>(&v) || dynamic_cast<const Catalog*>(&v);
}

// A loaded catalog points at its sibling outputs again.
void relink(Outputs& outputs)
{
    for (auto& [name, value] : outputs) {
        auto* c = const_cast<Catalog*>(dynamic_cast<const Catalog*>(value.get()));
        if (!c) continue;
        c->x2u = std::dynamic_pointer_cast<const Volume>(outputs.at("x2u"));
        c->objects = std::dynamic_pointer_cast<const Labels>(outputs.at("objects"));
        c->u2xMedial = std::dynamic_pointer_cast<const Image2D>(outputs.at("u2x_medial"));
        c->u2xBoundary = std::dynamic_pointer_cast<const Image2D>(outputs.at("u2x_boundary"));
    }
}

}  // namespace

fs::path defaultCacheDir()
{
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return fs::path(xdg) / "mgr";
    if (const char* home = std::getenv("HOME"); home && *home) return fs::path(home) / ".cache" / "mgr";
    return fs::temp_directory_path() / "mgr-cache";
}

DiskCache::DiskCache(fs::path dir) : dir_(std::move(dir)) {}

fs::path DiskCache::fileFor(std::uint64_t hash) const { return dir_ / (hashHex(hash) + ".mgrc"); }

std::optional<Outputs> DiskCache::load(std::uint64_t hash) const
{
    std::ifstream in(fileFor(hash), std::ios::binary);
    if (!in) return std::nullopt;
    try {
        char magic[sizeof kMagic - 1];
        in.read(magic, sizeof magic);
        if (!in || std::memcmp(magic, kMagic, sizeof magic) != 0) return std::nullopt;
        Outputs outputs;
        const auto count = get<std::uint32_t>(in);
        for (std::uint32_t i = 0; i < count; ++i) {
            const std::string name = getString(in);
            const auto kind = get<std::uint8_t>(in);
            if (kind == kLabels) {
                auto labels = std::make_shared<Labels>();
                getVolume(in, *labels);
                getTable(in, labels->table);
                outputs[name] = labels;
            } else if (kind == kVolume) {
                auto volume = std::make_shared<Volume>();
                getVolume(in, *volume);
                outputs[name] = volume;
            } else if (kind == kImage) {
                auto image = std::make_shared<Image2D>();
                getImage(in, *image);
                outputs[name] = image;
            } else {
                auto catalog = std::make_shared<Catalog>();
                getCatalog(in, *catalog);
                outputs[name] = catalog;
            }
        }
        relink(outputs);
        return outputs;
    } catch (const IoError&) {
        return std::nullopt;  // a damaged cache entry is recomputed, never trusted
    } catch (const std::out_of_range&) {
        return std::nullopt;  // a catalog without its maps
    }
}

bool DiskCache::store(std::uint64_t hash, const Outputs& outputs) const
{
    for (const auto& [name, value] : outputs)
        if (!storable(*value)) return false;
    std::error_code ec;
    fs::create_directories(dir_, ec);
    try {
        writeFileAtomically(fileFor(hash), [&](std::ostream& out) {
            out.write(kMagic, sizeof kMagic - 1);
            put<std::uint32_t>(out, static_cast<std::uint32_t>(outputs.size()));
            for (const auto& [name, value] : outputs) {
                putString(out, name);
                const Kind kind = kindOf(*value);
                put<std::uint8_t>(out, kind);
                if (kind == kCatalog) putCatalog(out, dynamic_cast<const Catalog&>(*value));
                else if (kind == kImage) putImage(out, dynamic_cast<const Image2D&>(*value));
                else putVolume(out, dynamic_cast<const Volume&>(*value));
                if (kind == kLabels) putTable(out, dynamic_cast<const Labels&>(*value).table);
            }
        });
    } catch (const IoError&) {
        return false;  // a cache that cannot be written only costs time
    } catch (const std::out_of_range&) {
        return false;
    }
    return true;
}

}  // namespace mgr
