// The surface of one label by marching cubes (ITK's BinaryMask3DMeshSource), shared by
// shape.mesh (its output) and shape.medial (the fit's accuracy is measured against it).
#include "nodes/shape/label_surface.h"

#include <itkBinaryMask3DMeshSource.h>
#include <itkImage.h>
#include <itkMesh.h>

#include <map>
#include <optional>

#include "runtime/engine/scene_error.h"
#include "runtime/io/itk_image.h"

namespace mgr {
namespace {

using MaskImage = itk::Image<std::uint8_t, 3>;
using ItkMesh = itk::Mesh<double, 3>;
constexpr std::uint8_t kInside = 1;

// The label's voxels as index bounds, or nothing when no voxel has the value.
std::optional<std::pair<glm::ivec3, glm::ivec3>> labelBounds(const Labels& labels, int value)
{
    const Geometry& g = labels.geometry;
    glm::ivec3 lo(g.size), hi(-1);
    for (int k = 0; k < g.size.z; ++k)
        for (int j = 0; j < g.size.y; ++j)
            for (int i = 0; i < g.size.x; ++i)
                if (labels.at(labels.index(i, j, k)) == value) {
                    lo = glm::min(lo, glm::ivec3(i, j, k));
                    hi = glm::max(hi, glm::ivec3(i, j, k));
                }
    if (hi.x < 0) return std::nullopt;
    return std::make_pair(lo, hi);
}

// The label as a 0/1 mask over its bounding box with one voxel of background all round, so that
// a label touching the edge of its grid still gets a closed surface. Returns nullptr when no
// voxel has the value.
MaskImage::Pointer maskOf(const Labels& labels, int value)
{
    const auto bounds = labelBounds(labels, value);
    if (!bounds) return nullptr;
    const auto [lo, hi] = *bounds;
    const Geometry& g = labels.geometry;
    Geometry padded = g;
    padded.size = hi - lo + glm::ivec3(3);
    padded.origin = g.indexToWorld(glm::dvec3(lo) - 1.0);
    auto mask = makeItkImage<MaskImage>(padded);
    mask->FillBuffer(0);
    std::uint8_t* out = mask->GetBufferPointer();
    for (int k = lo.z; k <= hi.z; ++k)
        for (int j = lo.y; j <= hi.y; ++j)
            for (int i = lo.x; i <= hi.x; ++i) {
                if (labels.at(labels.index(i, j, k)) != value) continue;
                const glm::ivec3 p = glm::ivec3(i, j, k) - lo + 1;
                const std::size_t at = (static_cast<std::size_t>(p.z) * static_cast<std::size_t>(padded.size.y) +
                                        static_cast<std::size_t>(p.y)) * static_cast<std::size_t>(padded.size.x) +
                                       static_cast<std::size_t>(p.x);
                out[at] = kInside;
            }
    return mask;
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

}  // namespace

std::optional<Mesh> labelSurface(const Labels& labels, int value)
{
    const MaskImage::Pointer mask = maskOf(labels, value);
    if (!mask) return std::nullopt;
    Mesh mesh = marchingCubes(mask);
    faceOutward(mesh);
    mesh.computeNormals();
    return mesh;
}

}  // namespace mgr
