#include "runtime/model/volume.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <iomanip>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>

#include "runtime/base/limits.h"
#include "runtime/base/text.h"
#include "runtime/engine/scene_error.h"

namespace mgr {

namespace {
struct ScalarInfo {
    ScalarType type;
    const char* name;
    const char* shortName;
    std::size_t size;
};
constexpr ScalarInfo kScalars[] = {
    {ScalarType::U8, "uint8", "u8", 1},     {ScalarType::I8, "int8", "i8", 1},
    {ScalarType::U16, "uint16", "u16", 2},  {ScalarType::I16, "int16", "i16", 2},
    {ScalarType::U32, "uint32", "u32", 4},  {ScalarType::I32, "int32", "i32", 4},
    {ScalarType::F32, "float32", "f32", 4}, {ScalarType::F64, "float64", "f64", 8},
};

const ScalarInfo& info(ScalarType type)
{
    for (const auto& s : kScalars)
        if (s.type == type) return s;
    return kScalars[0];
}

template <class T> double readAs(const std::byte* p) { T v; std::memcpy(&v, p, sizeof v); return static_cast<double>(v); }

template <class T> void writeAs(std::byte* p, double value)
{
    T v;
    if constexpr (std::is_integral_v<T>) {
        const double lo = static_cast<double>(std::numeric_limits<T>::lowest());
        const double hi = static_cast<double>(std::numeric_limits<T>::max());
        v = static_cast<T>(std::clamp(std::round(value), lo, hi));
    } else {
        v = static_cast<T>(value);
    }
    std::memcpy(p, &v, sizeof v);
}

double readScalar(ScalarType type, const std::byte* p)
{
    return visitScalar(type, [p](auto t) { return readAs<typename decltype(t)::type>(p); });
}

void writeScalar(ScalarType type, std::byte* p, double value)
{
    visitScalar(type, [p, value](auto t) { writeAs<typename decltype(t)::type>(p, value); });
}
}  // namespace

std::string vec3Text(const glm::dvec3& v, const char* separator)
{
    std::ostringstream out;
    // + 0.0 turns -0 into 0: direction cosines print as "-1 0 0", not "-1 -0 0".
    out << std::setprecision(6) << v.x + 0.0 << separator << v.y + 0.0 << separator << v.z + 0.0;
    return out.str();
}

std::size_t scalarSize(ScalarType type) { return info(type).size; }

float unitScale(ScalarType type)
{
    switch (type) {
    case ScalarType::U8: return 1.0f / 255.0f;
    case ScalarType::U16: return 1.0f / 65535.0f;
    default: return 1.0f;
    }
}
const char* scalarName(ScalarType type) { return info(type).name; }

std::optional<ScalarType> scalarFromName(const std::string& name)
{
    for (const auto& s : kScalars)
        if (name == s.name || name == s.shortName) return s.type;
    return std::nullopt;
}

bool isIntegral(ScalarType type) { return type != ScalarType::F32 && type != ScalarType::F64; }

std::size_t Geometry::voxelCount() const
{
    return static_cast<std::size_t>(size.x) * static_cast<std::size_t>(size.y) * static_cast<std::size_t>(size.z);
}

glm::dmat3 rigidRotation(const glm::dvec3& rotateDegrees)
{
    const glm::dvec3 r = glm::radians(rotateDegrees);
    return glm::dmat3(glm::rotate(glm::dmat4(1.0), r.z, {0, 0, 1})) * glm::dmat3(glm::rotate(glm::dmat4(1.0), r.y, {0, 1, 0})) *
           glm::dmat3(glm::rotate(glm::dmat4(1.0), r.x, {1, 0, 0}));
}

glm::dmat3 RigidMotion::rotation() const { return rigidRotation(rotateDegrees); }

glm::dvec3 RigidMotion::apply(const glm::dvec3& p, const glm::dvec3& ownCentre) const
{
    const glm::dvec3 pivot = center.value_or(ownCentre);
    return rotation() * (p - pivot) + pivot + translate;
}

Geometry rigidlyMoved(const Geometry& g, const RigidMotion& motion)
{
    Geometry moved = g;
    moved.direction = motion.rotation() * g.direction;
    moved.origin = motion.apply(g.origin, g.centre());
    return moved;
}

void moveRigidly(Volume& v, const RigidMotion& motion)
{
    if (!v.unmoved) v.unmoved = v.geometry;
    v.geometry = rigidlyMoved(v.geometry, motion);
}

void turnVectors(Volume& vectors, const glm::dmat3& r)
{
    for (std::size_t i = 0; i < vectors.voxelCount(); ++i) {
        const glm::dvec3 d = r * glm::dvec3(vectors.at(i, 0), vectors.at(i, 1), vectors.at(i, 2));
        for (int k = 0; k < 3; ++k) vectors.set(i, k, d[k]);
    }
}

glm::dvec3 Geometry::indexToWorld(const glm::dvec3& index) const { return origin + direction * (spacing * index); }

glm::dmat4 indexToWorld(const Geometry& g)
{
    const glm::dmat3 m = g.direction * glm::dmat3(glm::dvec3(g.spacing.x, 0, 0), glm::dvec3(0, g.spacing.y, 0),
                                                  glm::dvec3(0, 0, g.spacing.z));
    glm::dmat4 out(m);
    out[3] = glm::dvec4(g.origin, 1.0);
    return out;
}

glm::dmat4 worldToTexture(const Geometry& g)
{
    glm::dmat4 indexToTex(1.0);
    for (int a = 0; a < 3; ++a) {
        indexToTex[a][a] = 1.0 / g.size[a];
        indexToTex[3][a] = 0.5 / g.size[a];
    }
    return indexToTex * glm::inverse(indexToWorld(g));
}

Bounds boundsOf(const Geometry& g)
{
    const glm::dmat4 m = indexToWorld(g);
    glm::dvec3 lo(1e300), hi(-1e300);
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 index{corner & 1 ? g.size.x - 0.5 : -0.5, corner & 2 ? g.size.y - 0.5 : -0.5,
                               corner & 4 ? g.size.z - 0.5 : -0.5};
        const glm::dvec3 w = glm::dvec3(m * glm::dvec4(index, 1.0));
        lo = glm::min(lo, w);
        hi = glm::max(hi, w);
    }
    return {0.5 * (lo + hi), 0.5 * glm::length(hi - lo)};
}

glm::dvec3 Geometry::worldToIndex(const glm::dvec3& world) const
{
    return (glm::inverse(direction) * (world - origin)) / spacing;
}

std::string Geometry::text() const
{
    return vec3Text(glm::dvec3(size)) + " at " + vec3Text(spacing) + " mm from (" + vec3Text(origin, ", ") + ")";
}

bool Geometry::sameGrid(const Geometry& other, double tolerance) const
{
    if (size != other.size) return false;
    for (int c = 0; c < 3; ++c) {
        if (std::abs(origin[c] - other.origin[c]) > tolerance) return false;
        if (std::abs(spacing[c] - other.spacing[c]) > tolerance) return false;
        for (int r = 0; r < 3; ++r)
            if (std::abs(direction[c][r] - other.direction[c][r]) > tolerance) return false;
    }
    return true;
}

void checkVolumeSize(const glm::ivec3& size, int components, ScalarType scalar, const std::string& what)
{
    if (size.x <= 0 || size.y <= 0 || size.z <= 0 || components <= 0)
        throw IoError(what + ": size " + std::to_string(size.x) + " x " + std::to_string(size.y) + " x " +
                      std::to_string(size.z) + " must be positive");
    // Long double: the product of three int dimensions and a size can overflow 64 bits.
    const long double bytes = static_cast<long double>(size.x) * size.y * size.z * components * scalarSize(scalar);
    checkBudget(what, std::to_string(size.x) + " x " + std::to_string(size.y) + " x " + std::to_string(size.z) + " x " +
                          std::to_string(components) + " " + scalarName(scalar),
                bytes);
}

Volume Volume::allocate(const Geometry& geometry, ScalarType scalar, int components)
{
    checkVolumeSize(geometry.size, components, scalar, "volume");
    Volume v;
    v.geometry = geometry;
    v.scalar = scalar;
    v.components = components;
    v.data.resize(geometry.voxelCount() * static_cast<std::size_t>(components) * scalarSize(scalar));
    v.range.assign(static_cast<std::size_t>(components), ValueRange{});
    return v;
}

std::size_t Volume::index(int i, int j, int k) const
{
    const auto& s = geometry.size;
    return (static_cast<std::size_t>(k) * static_cast<std::size_t>(s.y) + static_cast<std::size_t>(j)) *
               static_cast<std::size_t>(s.x) +
           static_cast<std::size_t>(i);
}

double Volume::at(std::size_t voxel, int component) const
{
    const std::size_t offset = (voxel * static_cast<std::size_t>(components) + static_cast<std::size_t>(component)) *
                               scalarSize(scalar);
    return readScalar(scalar, data.data() + offset);
}

void Volume::set(std::size_t voxel, int component, double value)
{
    const std::size_t offset = (voxel * static_cast<std::size_t>(components) + static_cast<std::size_t>(component)) *
                               scalarSize(scalar);
    writeScalar(scalar, data.data() + offset, value);
}

bool Volume::containsIndex(const glm::dvec3& index) const
{
    // Voxel centres are at integer indices; half a voxel beyond them still belongs to the grid.
    // Written so that a NaN index is outside.
    for (int c = 0; c < 3; ++c)
        if (!(index[c] >= -0.5 && index[c] <= geometry.size[c] - 0.5)) return false;
    return true;
}

double Volume::sampleNearest(const glm::dvec3& world, int component) const
{
    const glm::dvec3 position = geometry.worldToIndex(world);
    if (!containsIndex(position)) return std::numeric_limits<double>::quiet_NaN();
    const glm::ivec3 n = glm::clamp(glm::ivec3(glm::round(position)), glm::ivec3(0), geometry.size - 1);
    return at(index(n.x, n.y, n.z), component);
}

double Volume::sampleLinear(const glm::dvec3& world, int component) const
{
    const glm::dvec3 position = geometry.worldToIndex(world);
    if (!containsIndex(position)) return std::numeric_limits<double>::quiet_NaN();
    // Clamp to the centres so the half-voxel border repeats the edge value, as GL's CLAMP_TO_EDGE.
    const glm::dvec3 p = glm::clamp(position, glm::dvec3(0.0), glm::dvec3(geometry.size - 1));
    const glm::ivec3 lo = glm::ivec3(glm::floor(p));
    const glm::ivec3 hi = glm::min(lo + 1, geometry.size - 1);
    const glm::dvec3 f = p - glm::dvec3(lo);
    double sum = 0.0;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::ivec3 c{corner & 1 ? hi.x : lo.x, corner & 2 ? hi.y : lo.y, corner & 4 ? hi.z : lo.z};
        const double w = (corner & 1 ? f.x : 1 - f.x) * (corner & 2 ? f.y : 1 - f.y) * (corner & 4 ? f.z : 1 - f.z);
        if (w > 0.0) sum += w * at(index(c.x, c.y, c.z), component);
    }
    return sum;
}

std::vector<float> Volume::floats() const
{
    std::vector<float> out(voxelCount() * static_cast<std::size_t>(components));
    visitScalar(scalar, [&](auto t) {
        using T = typename decltype(t)::type;
        for (std::size_t i = 0; i < out.size(); ++i) out[i] = static_cast<float>(readAs<T>(data.data() + i * sizeof(T)));
    });
    return out;
}

void Volume::computeRange()
{
    range.assign(static_cast<std::size_t>(components),
                 ValueRange{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()});
    const std::size_t c = static_cast<std::size_t>(components), n = voxelCount() * c;
    visitScalar(scalar, [&](auto t) {  // the type switch once, not per value as at() has it
        using T = typename decltype(t)::type;
        for (std::size_t i = 0; i < n; ++i) {
            const double x = readAs<T>(data.data() + i * sizeof(T));
            if (std::isnan(x)) continue;
            auto& r = range[i % c];
            r.min = std::min(r.min, x);
            r.max = std::max(r.max, x);
        }
    });
}

std::string Volume::describe() const
{
    std::ostringstream out;
    const auto& g = geometry;
    out << g.size.x << " x " << g.size.y << " x " << g.size.z;
    if (components > 1) out << " x " << components << " components";
    out << " " << scalarName(scalar) << ", spacing " << vec3Text(g.spacing, " x ") << " mm";
    if (!range.empty()) {
        out << ", range";
        for (const auto& r : range) out << " [" << r.min << ", " << r.max << "]";
        if (!units.empty()) out << " " << units;
    }
    return out.str();
}

const LabelEntry* LabelTable::find(int value) const
{
    for (const auto& e : entries)
        if (e.value == value) return &e;
    return nullptr;
}

glm::vec4 paletteColor(int value)
{
    if (value == 0) return glm::vec4(0.0f);
    // Golden-angle hue steps keep neighbouring labels apart; fixed saturation and value.
    const float hue = std::fmod(static_cast<float>(value) * 137.507764f, 360.0f) / 60.0f;
    const float s = 0.65f, v = 0.95f;
    const float c = v * s;
    const float x = c * (1.0f - std::abs(std::fmod(hue, 2.0f) - 1.0f));
    const float m = v - c;
    glm::vec3 rgb;
    switch (static_cast<int>(hue)) {
    case 0: rgb = {c, x, 0}; break;
    case 1: rgb = {x, c, 0}; break;
    case 2: rgb = {0, c, x}; break;
    case 3: rgb = {0, x, c}; break;
    case 4: rgb = {x, 0, c}; break;
    default: rgb = {c, 0, x}; break;
    }
    return glm::vec4(rgb + m, 1.0f);
}

std::string LabelTable::nameOf(int value) const
{
    const LabelEntry* e = find(value);
    return e && !e->name.empty() ? e->name : "label " + std::to_string(value);
}

glm::vec4 LabelTable::colorOf(int value) const
{
    if (const LabelEntry* e = find(value)) return e->color;
    return paletteColor(value);
}

std::vector<std::pair<int, std::size_t>> Labels::histogram() const
{
    std::map<int, std::size_t> counts;
    const std::size_t n = voxelCount();
    for (std::size_t v = 0; v < n; ++v) ++counts[static_cast<int>(at(v))];
    return {counts.begin(), counts.end()};
}

// The voxel index, then each component's value, linear (and nearest) or as a label.
std::string Volume::probe(double x, double y, double z) const
{
    const glm::dvec3 world{x, y, z};
    const glm::dvec3 index = geometry.worldToIndex(world);
    std::ostringstream out;
    out << "index:  " << vec3Text(index, ", ") << "\n";
    if (!containsIndex(index)) {
        out << "value:  outside the grid\n";
        return out.str();
    }
    const auto* labels = dynamic_cast<const Labels*>(this);
    for (int c = 0; c < components; ++c) {
        const double nearest = sampleNearest(world, c);
        out << "value" << (components > 1 ? "[" + std::to_string(c) + "]" : std::string()) << ": ";
        if (labels) {
            const LabelEntry* e = labels->table.find(static_cast<int>(nearest));
            out << "label " << nearest << (e ? " " + e->name : std::string()) << "\n";
        } else {
            out << sampleLinear(world, c) << (units.empty() ? "" : " " + units) << " (linear), " << nearest
                << " (nearest voxel)\n";
        }
    }
    return out.str();
}

double Field::largest() const
{
    double most = 0;
    for (size_t i = 0; i < voxelCount(); ++i)
        most = std::max(most, std::sqrt(at(i, 0) * at(i, 0) + at(i, 1) * at(i, 1) + at(i, 2) * at(i, 2)));
    return most;
}

bool Field::quantizeToBytes()
{
    const double step = 8.0 * std::min({geometry.spacing.x, geometry.spacing.y, geometry.spacing.z}) / 128.0;
    for (std::size_t i = 0; i < voxelCount(); ++i)
        for (int c = 0; c < 3; ++c)
            if (std::abs(at(i, c)) > 128.0 * step) return false;
    storage = Storage::Byte;
    byteStep = step;
    for (std::size_t i = 0; i < voxelCount(); ++i)
        for (int c = 0; c < 3; ++c) set(i, c, (static_cast<double>(byteAt(i, c)) - 128.0) * step);
    return true;
}

std::uint8_t Field::byteAt(std::size_t voxel, int component) const
{
    return static_cast<std::uint8_t>(std::clamp(std::lround(at(voxel, component) / byteStep) + 128, 0l, 255l));
}

std::string Field::describe() const
{
    std::ostringstream out;
    out << "displacement field " << geometry.size.x << " x " << geometry.size.y << " x " << geometry.size.z << ", largest "
        << std::fixed << std::setprecision(2) << largest() << " mm";
    if (storage == Storage::Float16) out << ", half float";
    if (storage == Storage::Byte) out << ", 8-bit in steps of " << std::setprecision(4) << byteStep << " mm";
    return out.str();
}

std::string Labels::describe() const
{
    std::ostringstream out;
    out << Volume::describe();
    const auto counts = histogram();
    int present = 0;
    for (const auto& [value, count] : counts)
        if (value != 0) ++present;
    out << ", " << present << (present == 1 ? " label" : " labels") << " present";
    if (!table.entries.empty()) out << ", table of " << table.entries.size();
    return out.str();
}

double Image2D::at(int x, int y, int channel) const
{
    const std::size_t offset =
        ((static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) *
             static_cast<std::size_t>(channels) +
         static_cast<std::size_t>(channel)) *
        scalarSize(scalar);
    return readScalar(scalar, data.data() + offset);
}

std::string Image2D::describe() const
{
    return std::to_string(width) + " x " + std::to_string(height) + " x " + std::to_string(channels) + " " +
           scalarName(scalar);
}

}  // namespace mgr
