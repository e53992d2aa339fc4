// image.field: a displacement field from a vector file, as world mm on its own grid.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "runtime/engine/node_context.h"
#include "runtime/io/volume_io.h"
#include "runtime/model/volume.h"

namespace mgr {
namespace {

// A file's vectors, as written by ITK, elastix/transformix (-def all), ANTs and plastimatch:
// displacements in world mm (LPS, ITK's physical space), one per voxel.
void fromDisplacements(const Volume& file, Field& field, double scale)
{
    for (size_t i = 0; i < file.voxelCount(); ++i)
        for (int c = 0; c < 3; ++c) field.set(i, c, file.at(i, c) * scale);
}

// The seed's ImMap h-fields (L7201–7267): each voxel holds its destination in the field's
// voxel coordinates. Subtracting the identity (MGR_SUBTRACT_IDENTITY_FLAG) leaves a voxel
// displacement, which the grid's spacing and direction make world mm.
void fromDestinations(const Volume& file, Field& field, double scale)
{
    const Geometry& g = file.geometry;
    for (int k = 0; k < g.size.z; ++k)
        for (int j = 0; j < g.size.y; ++j)
            for (int i = 0; i < g.size.x; ++i) {
                const size_t n = file.index(i, j, k);
                const glm::dvec3 voxels = glm::dvec3(file.at(n, 0), file.at(n, 1), file.at(n, 2)) - glm::dvec3(i, j, k);
                const glm::dvec3 mm = g.direction * (g.spacing * voxels) * scale;
                for (int c = 0; c < 3; ++c) field.set(n, c, mm[c]);
            }
}

// A rigid motion moves the grid and turns the vectors with it.
void moveRigidly(const NodeContext& c, Field& field)
{
    const auto motion = c.transform();
    if (!motion) return;
    moveRigidly(field, *motion);
    turnVectors(field, motion->rotation());
}

// The field's source: `file`, or `volume` (another node's vector volume, e.g. a phantom's).
const char* sourceKey(const NodeContext& c) { return c.has("file") ? "file" : "volume"; }

// A known smooth field for tests and accuracy figures (the colour transfer's deformed brain):
// d(x) = A (sin 2pi y/L, sin 2pi z/L, sin 2pi x/L) over the box of `wave.over`, on a grid of
// `wave.spacing` mm with its direction. x -> x + d(x) stays one to one while 2 pi A / L < 1: its
// Jacobian's determinant is 1 + (2 pi A / L)^3 cos cos cos.
struct Wave {
    double amplitude = 0, wavelength = 1;
    glm::dvec3 at(const glm::dvec3& x) const
    {
        const double k = 2.0 * std::numbers::pi / wavelength;
        return amplitude * glm::dvec3(std::sin(k * x.y), std::sin(k * x.z), std::sin(k * x.x));
    }
};

Wave waveOf(NodeContext& c)
{
    const Wave w{c.number("wave.amplitude"), c.number("wave.wavelength")};
    const double slope = 2.0 * std::numbers::pi * std::abs(w.amplitude) / w.wavelength;
    if (!(slope < 1.0)) {
        std::ostringstream text;
        text << std::setprecision(3) << "2 pi amplitude / wavelength is " << slope << ": the field folds space over (keep it below 1)";
        throw c.error("wave.amplitude", text.str());
    }
    return w;
}

Volume waveField(NodeContext& c)
{
    const Wave w = waveOf(c);
    const Geometry& over = c.inputAs<Volume>("wave.over").geometry;
    Geometry g = over;
    g.spacing = glm::dvec3(c.number("wave.spacing"));
    g.size = glm::max(glm::ivec3(2), glm::ivec3(glm::ceil(glm::dvec3(over.size - 1) * over.spacing / g.spacing)) + 1);
    Volume v = Volume::allocate(g, ScalarType::F32, 3);
    for (int k = 0; k < g.size.z; ++k)
        for (int j = 0; j < g.size.y; ++j)
            for (int i = 0; i < g.size.x; ++i) {
                const glm::dvec3 d = w.at(g.indexToWorld({i, j, k}));
                for (int a = 0; a < 3; ++a) v.set(v.index(i, j, k), a, d[a]);
            }
    return v;
}

void checkComponents(NodeContext& c, int components)
{
    if (components != 3)
        throw c.error(sourceKey(c), "'" + c.text(sourceKey(c)) + "' has " + std::to_string(components) + " component" +
                                        (components == 1 ? "" : "s") + " per voxel; a displacement field has 3 (a vector " +
                                        (c.has("file") ? "file" : "volume") + (components == 1 ? ", not a scalar volume" : "") + ")");
}

void check(NodeContext& c)
{
    if (int(c.has("file")) + int(c.has("volume")) + int(c.has("wave")) != 1)
        throw c.error("file", "give a 'file', a 'volume' or a 'wave', one of them");
    if (c.has("wave")) waveOf(c);
    if (!c.has("file")) return;
    try {
        checkComponents(c, readVolumeInfo(c.file("file")).components);
    } catch (const IoError& e) {
        throw c.error("file", e.what());
    }
}

Volume source(NodeContext& c)
{
    if (c.has("wave")) return waveField(c);
    if (c.has("volume")) {
        const Volume& v = c.inputAs<Volume>("volume");
        checkComponents(c, v.components);
        return v;
    }
    try {
        return readVolume(c.file("file"));
    } catch (const IoError& e) {
        throw c.error("file", e.what());
    }
}

Outputs evaluate(NodeContext& c)
{
    const Volume file = source(c);
    auto field = std::make_shared<Field>();
    static_cast<Volume&>(*field) = Volume::allocate(file.geometry, ScalarType::F32, 3);
    field->units = "mm";
    const double scale = c.number("scale");
    if (c.text("convention") == "destination_voxels") fromDestinations(file, *field, scale);
    else fromDisplacements(file, *field, scale);
    moveRigidly(c, *field);
    if (c.text("precision") == "float16") field->storage = Field::Storage::Float16;
    if (c.text("precision") == "uint8" && !field->quantizeToBytes()) {
        const glm::dvec3 spacing = field->geometry.spacing;
        double most = 0;
        for (std::size_t i = 0; i < field->voxelCount(); ++i)
            for (int k = 0; k < 3; ++k) most = std::max(most, std::abs(field->at(i, k)));
        std::ostringstream text;
        text << std::setprecision(3) << "a displacement component reaches " << most << " mm, past the 8-bit range of 8 voxels ("
             << 8.0 * std::min({spacing.x, spacing.y, spacing.z}) << " mm): use float16 or float32";
        throw c.error("precision", text.str());
    }
    field->computeRange();
    return {{"field", field}};
}

const NodeRegistration registration{NodeTypeDef{
    .name = "image.field",
    .doc = "A displacement field from a vector NRRD, NIfTI or MetaImage file (ITK, elastix, ANTs, plastimatch), an ImMap h-field, or another node's vector volume.",
    .inputs = {{"volume", {Volume::kType}, Arity::Optional}, {"wave.over", {Volume::kType, Labels::kType}, Arity::Optional}},
    .outputs = {{"field", Field::kType, "per voxel, a displacement in world mm, on the file's grid"}},
    .fileParams = {"file"},
    .cache = CachePolicy::Memory,
    .check = check,
    .evaluate = evaluate,
}};

}  // namespace
}  // namespace mgr
