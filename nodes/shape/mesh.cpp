// shape.mesh: a triangle surface from a mesh file (OBJ, PLY, STL, OFF, glTF, BYU with the seed's
// sidecars), or the surface of one label by marching cubes (ITK's BinaryMask3DMeshSource).
#include <itkBinaryMask3DMeshSource.h>
#include <itkImage.h>
#include <itkMesh.h>

#include <algorithm>
#include <map>

#include "runtime/io/itk_image.h"
#include "runtime/io/mesh_io.h"
#include "runtime/model/mesh.h"
#include "runtime/engine/node_context.h"
#include "runtime/base/text.h"
#include "runtime/model/volume.h"

namespace mgr {
namespace {

using MaskImage = itk::Image<std::uint8_t, 3>;
using ItkMesh = itk::Mesh<double, 3>;
constexpr std::uint8_t kInside = 1;

void check(NodeContext& c)
{
    if (c.has("label") && !c.has("labels"))
        throw c.error("label", "'label' chooses a value of 'labels'; this node reads 'file'");
    if (!c.has("file")) return;
    const std::string ext = meshExtension(c.file("file"));
    const auto& known = meshReadExtensions();
    if (std::find(known.begin(), known.end(), ext) == known.end())
        throw c.error("file", "unsupported mesh format '" + ext + "' (supported: " + join(known, ", ") + ")");
}

// The label as a 0/1 mask with one voxel of background all round, so that a label touching the
// edge of its grid still gets a closed surface. Returns nullptr when no voxel has the value.
MaskImage::Pointer maskOf(const Labels& labels, int value)
{
    const Geometry& g = labels.geometry;
    Geometry padded = g;
    padded.size += glm::ivec3(2);
    padded.origin = g.indexToWorld(glm::dvec3(-1.0));
    auto mask = makeItkImage<MaskImage>(padded);
    mask->FillBuffer(0);
    std::uint8_t* out = mask->GetBufferPointer();
    std::size_t inside = 0;
    for (int k = 0; k < g.size.z; ++k)
        for (int j = 0; j < g.size.y; ++j)
            for (int i = 0; i < g.size.x; ++i) {
                if (labels.at(labels.index(i, j, k)) != value) continue;
                const std::size_t at = (static_cast<std::size_t>(k + 1) * static_cast<std::size_t>(padded.size.y) +
                                        static_cast<std::size_t>(j + 1)) * static_cast<std::size_t>(padded.size.x) +
                                       static_cast<std::size_t>(i + 1);
                out[at] = kInside;
                ++inside;
            }
    return inside ? mask : nullptr;
}

// Marching cubes on the mask; ITK places the points in world millimetres through the image's
// origin, spacing and direction.
Mesh marchingCubes(const MaskImage::Pointer& mask)
{
    auto source = itk::BinaryMask3DMeshSource<MaskImage, ItkMesh>::New();
    source->SetInput(mask);
    source->SetObjectValue(kInside);
    try {
        source->Update();
    } catch (const itk::ExceptionObject& e) {
        throw RuntimeError(std::string("marching cubes (itk::BinaryMask3DMeshSource) failed: ") + e.GetDescription());
    }
    const ItkMesh* surface = source->GetOutput();
    Mesh m;
    std::map<ItkMesh::PointIdentifier, std::uint32_t> index;  // ITK's point ids need not be dense
    for (auto p = surface->GetPoints()->Begin(); p != surface->GetPoints()->End(); ++p) {
        index[p.Index()] = static_cast<std::uint32_t>(m.positions.size());
        const auto& q = p.Value();
        m.positions.push_back({static_cast<float>(q[0]), static_cast<float>(q[1]), static_cast<float>(q[2])});
    }
    for (auto cell = surface->GetCells()->Begin(); cell != surface->GetCells()->End(); ++cell) {
        if (cell.Value()->GetNumberOfPoints() != 3) continue;
        const auto* id = cell.Value()->PointIdsBegin();
        m.triangles.push_back({index.at(id[0]), index.at(id[1]), index.at(id[2])});
    }
    return m;
}

// ITK winds its triangles outward in index space; a grid whose direction is a mirror (det < 0,
// common for LPS images stored RAS-first) turns them inward in the world. The sign of the volume
// the whole surface encloses tells which, so a cavity's surface, wound like the rest, still
// faces away from the object (measured on spheres: docs/meshes.md).
void faceOutward(Mesh& m)
{
    double volume6 = 0;
    for (const auto& t : m.triangles)
        volume6 += glm::dot(glm::dvec3(m.positions[t.x]), glm::cross(glm::dvec3(m.positions[t.y]), glm::dvec3(m.positions[t.z])));
    if (volume6 < 0)
        for (auto& t : m.triangles) std::swap(t.y, t.z);
}

std::shared_ptr<Mesh> surfaceOfLabel(const NodeContext& c)
{
    const auto& labels = c.inputAs<Labels>("labels");
    const int value = c.integer("label");
    const MaskImage::Pointer mask = maskOf(labels, value);
    if (!mask) {
        std::vector<std::string> present;
        for (const auto& [v, count] : labels.histogram())
            if (v != 0 && present.size() < 12) present.push_back(std::to_string(v));
        throw c.error("label", "no voxel of '" + c.text("labels") + "' has the value " + std::to_string(value) +
                                   " (present: " + (present.empty() ? "none" : join(present, ", ")) + ")");
    }
    auto mesh = std::make_shared<Mesh>(marchingCubes(mask));
    faceOutward(*mesh);
    mesh->computeNormals();
    return mesh;
}

Outputs evaluate(NodeContext& c)
{
    check(c);
    if (c.has("labels")) return {{"mesh", surfaceOfLabel(c)}};
    try {
        return {{"mesh", std::make_shared<Mesh>(readMesh(c.file("file")))}};
    } catch (const IoError& e) {
        throw c.error("file", e.what());
    }
}

const NodeRegistration registration{NodeTypeDef{
    .name = "shape.mesh",
    .doc = "A triangle surface from a mesh file (OBJ, PLY, STL, OFF, glTF, BYU) or from one label by marching cubes.",
    .inputs = {{"labels", {Labels::kType}, Arity::Optional}},
    .outputs = {{"mesh", Mesh::kType, "world positions (mm, LPS), unit normals, and (u, v, t) and medial positions when the file has them"}},
    .fileParams = {"file"},
    .cache = CachePolicy::Memory,
    .check = check,
    .evaluate = evaluate,
}};

}  // namespace
}  // namespace mgr
