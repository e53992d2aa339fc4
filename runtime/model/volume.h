#pragma once
// Volumes, label volumes and 2D images as they flow between nodes, in their native voxel type
// (a 16-bit CT stays 16-bit), with the index-to-world transform ITK and DICOM use.
#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "runtime/engine/port.h"

namespace mgr {

enum class ScalarType : std::uint8_t { U8, I8, U16, I16, U32, I32, F32, F64 };

std::size_t scalarSize(ScalarType type);
// What a stored value means in [0, 1] (an image's texel): integers by their type's range
// (U8 / 255, U16 / 65535), floats as they are.
float unitScale(ScalarType type);
const char* scalarName(ScalarType type);  // "uint8", "int16", "float32", ...
// Accepts the scene spelling ("u8", "i16", "u16", "f32", ...) and the long names.
std::optional<ScalarType> scalarFromName(const std::string& name);
bool isIntegral(ScalarType type);

// Calls f(std::type_identity<T>{}) with the C++ type T of `type`: the one switch over scalar
// types, for code that needs the type itself (reading, writing, converting).
template <class F> decltype(auto) visitScalar(ScalarType type, F&& f)
{
    switch (type) {
    case ScalarType::U8: return f(std::type_identity<std::uint8_t>{});
    case ScalarType::I8: return f(std::type_identity<std::int8_t>{});
    case ScalarType::U16: return f(std::type_identity<std::uint16_t>{});
    case ScalarType::I16: return f(std::type_identity<std::int16_t>{});
    case ScalarType::U32: return f(std::type_identity<std::uint32_t>{});
    case ScalarType::I32: return f(std::type_identity<std::int32_t>{});
    case ScalarType::F32: return f(std::type_identity<float>{});
    case ScalarType::F64: break;
    }
    return f(std::type_identity<double>{});
}

// Where a grid sits in the world (millimetres, LPS): world = origin + direction * (spacing * index).
// Column i of `direction` is the world direction of index axis i.
struct Geometry {
    glm::ivec3 size{0};
    glm::dvec3 origin{0.0};
    glm::dvec3 spacing{1.0};
    glm::dmat3 direction{1.0};

    std::size_t voxelCount() const;
    glm::dvec3 indexToWorld(const glm::dvec3& index) const;
    glm::dvec3 worldToIndex(const glm::dvec3& world) const;
    glm::dvec3 centre() const { return indexToWorld(glm::dvec3(size - 1) / 2.0); }  // the middle voxel's, world mm
    bool sameGrid(const Geometry& other, double tolerance = 1e-6) const;
    std::string text() const;  // "128 x 96 x 96 at 3 x 3 x 2.5 mm from (-190.5, -142.5, -118.75)", for messages
};

// "1 x 2 x 3" (or with another separator), 6 significant digits, no "-0".
std::string vec3Text(const glm::dvec3& v, const char* separator = " x ");

// The grid's transforms as matrices: index -> world mm, and world mm -> texture [0,1]^3 with
// voxel centres at (i + 0.5) / n (how the GPU samples it).
glm::dmat4 indexToWorld(const Geometry& g);
glm::dmat4 worldToTexture(const Geometry& g);

// The world-space box of a grid (voxel edges, not centres): centre and bounding radius.
struct Bounds {
    glm::dvec3 center{0.0};
    double radius = 1.0;
};
Bounds boundsOf(const Geometry& g);

// A scene's `transform` (the seed's rigid error): rotate (degrees about world x, then y, then z)
// about `center`, then translate (mm). Without a center, each node turns about its own centre
// (a grid's, a mesh's box); nodes meant to move together are given the same one.
struct RigidMotion {
    glm::dvec3 translate{0.0};
    glm::dvec3 rotateDegrees{0.0};
    std::optional<glm::dvec3> center;

    glm::dmat3 rotation() const;
    // Where the motion takes world point p, turning about `center`, else about ownCentre.
    glm::dvec3 apply(const glm::dvec3& p, const glm::dvec3& ownCentre) const;
};
glm::dmat3 rigidRotation(const glm::dvec3& rotateDegrees);  // about x, then y, then z
// The grid carried by the motion (its own centre: the middle voxel's).
Geometry rigidlyMoved(const Geometry& g, const RigidMotion& motion);
// Turns every voxel's 3-vector (a displacement field's) by r.
class Volume;
void turnVectors(Volume& vectors, const glm::dmat3& r);
// Moves the volume's grid, keeping the grid it had first as `unmoved`.
void moveRigidly(Volume& v, const RigidMotion& motion);

struct Window {
    double center = 0.0;
    double width = 1.0;
};

struct ValueRange {
    double min = 0.0;
    double max = 0.0;
};

// Throws IoError naming `what` when a grid of this shape would exceed the memory budget
// (runtime/base/limits.h). Checked before allocating, so an absurd header cannot exhaust memory.
void checkVolumeSize(const glm::ivec3& size, int components, ScalarType scalar, const std::string& what);

// Zeroed memory from calloc, and no second zeroing by the vector: calloc gives a large block as
// fresh pages the kernel zeroes on first touch, so a big volume costs nothing until it is
// written, and it is written by whichever threads fill it. (A buffer shrunk and grown again
// within its capacity keeps its old bytes; MGR does not do that.)
template <class T> struct ZeroedAllocator {
    using value_type = T;
    ZeroedAllocator() = default;
    template <class U> ZeroedAllocator(const ZeroedAllocator<U>&) {}
    T* allocate(std::size_t n)
    {
        if (void* p = std::calloc(n, sizeof(T))) return static_cast<T*>(p);
        throw std::bad_alloc();
    }
    void deallocate(T* p, std::size_t) { std::free(p); }
    template <class U> void construct(U* p) { ::new (static_cast<void*>(p)) U; }  // already zero: no fill
    template <class U, class... Args> void construct(U* p, Args&&... args) { ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...); }
    template <class U> bool operator==(const ZeroedAllocator<U>&) const { return true; }
};
using VoxelBuffer = std::vector<std::byte, ZeroedAllocator<std::byte>>;

class Volume : public PortValue {
public:
    Geometry geometry;
    int components = 1;
    ScalarType scalar = ScalarType::F32;
    VoxelBuffer data;  // component fastest, then x, then y, then z
    std::vector<ValueRange> range;  // per component, filled by computeRange()
    std::string units;             // "HU" for CT, "Gy" for dose, "mm" for displacements
    std::optional<Window> window;
    // The grid before a rigid motion (the scene's `transform`, a rigid error): views frame it,
    // so that the error moves the anatomy in the picture, not the camera with it.
    std::optional<Geometry> unmoved;
    const Geometry& framing() const { return unmoved ? *unmoved : geometry; }

    // A zero-filled volume; checks the size limit first.
    static Volume allocate(const Geometry& geometry, ScalarType scalar, int components = 1);

    static constexpr PortType kType{"volume"};
    PortType type() const override { return kType; }
    std::string describe() const override;
    std::string probe(double x, double y, double z) const override;

    std::size_t voxelCount() const { return geometry.voxelCount(); }
    std::size_t index(int i, int j, int k) const;
    double at(std::size_t voxel, int component = 0) const;
    // Every value as float, components interleaved (voxel * components + component), in one pass:
    // for loops over the whole grid, where at()'s per-value type switch would dominate.
    std::vector<float> floats() const;
    void set(std::size_t voxel, int component, double value);
    // Trilinear in index space; NaN outside the grid (voxel centres span the grid).
    double sampleLinear(const glm::dvec3& world, int component = 0) const;
    double sampleNearest(const glm::dvec3& world, int component = 0) const;
    bool containsIndex(const glm::dvec3& index) const;

    void computeRange();

    template <class T> const T* as() const { return reinterpret_cast<const T*>(data.data()); }
    template <class T> T* as() { return reinterpret_cast<T*>(data.data()); }
};

struct LabelEntry {
    int value = 0;
    std::string name;
    glm::vec4 color{1.0f};  // RGBA in [0,1]
    std::optional<int> code;  // the atlas' own code (AAL's third column)
};

struct LabelTable {
    std::vector<LabelEntry> entries;
    const LabelEntry* find(int value) const;
    // The table's name, else "label <value>": tables are optional everywhere.
    std::string nameOf(int value) const;
    // The table's color, else a deterministic distinct color per value (0 is transparent).
    glm::vec4 colorOf(int value) const;
};

// A deterministic palette color for label `value` (golden-angle hues).
glm::vec4 paletteColor(int value);

// An integer volume of object labels with their names and colors.
class Labels : public Volume {
public:
    LabelTable table;
    std::vector<std::string> notes;  // what reading it decided for the user (overlapping segments)
    std::vector<std::string> warnings() const override { return notes; }

    static constexpr PortType kType{"labels"};
    PortType type() const override { return kType; }
    std::string describe() const override;
    // Label values present in the volume, sorted, with their voxel counts.
    std::vector<std::pair<int, std::size_t>> histogram() const;
};

// A displacement field: per voxel, three float components, the displacement in world mm (LPS),
// on the field's own grid. image.field makes one from the vector files registration tools
// write; warp fragments read it (docs/deformation.md).
class Field : public Volume {
public:
    // On the GPU as RGB32F, RGB16F (the seed's half-float), or RGB8 with a scaling constant
    // (the seed's unsigned bytes: steps of 1/16 voxel over +-8 voxels), to test its precision.
    enum class Storage { Float32, Float16, Byte } storage = Storage::Float32;
    double byteStep = 0.0;  // Byte: mm per step; value = (byte - 128) * byteStep

    // +-8 voxels of the finest axis in 256 steps: the displacements rounded to them (CPU and
    // GPU then read the same values). False, and nothing changed, where one lies outside.
    bool quantizeToBytes();
    std::uint8_t byteAt(std::size_t voxel, int component) const;

    static constexpr PortType kType{"field"};
    PortType type() const override { return kType; }
    std::string describe() const override;
    double largest() const;  // the largest displacement, mm
};

// A 2D image (texture, photograph, color map): channels interleaved, rows top-down as in the
// file (pixel (0,0) is the top-left corner).
class Image2D : public PortValue {
public:
    int width = 0;
    int height = 0;
    int channels = 4;
    ScalarType scalar = ScalarType::U8;
    std::vector<std::byte> data;
    // A lookup table's x axis: the data values at its first and last texel centre.
    std::optional<ValueRange> domain;

    static constexpr PortType kType{"image2d"};
    PortType type() const override { return kType; }
    std::string describe() const override;
    double at(int x, int y, int channel) const;
};

}  // namespace mgr
