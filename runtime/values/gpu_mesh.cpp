#include "runtime/values/gpu_mesh.h"

#include <cmath>

namespace mgr {

namespace {
template <class T> gl::Buffer bufferOf(const std::vector<T>& v) { return gl::Buffer(v.data(), v.size() * sizeof(T)); }

bool finite(const glm::vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }
}  // namespace

std::optional<std::string> meshProblem(const Mesh& m)
{
    if (m.triangles.empty()) return "the mesh has no faces (" + std::to_string(m.positions.size()) + " vertices)";
    for (size_t i = 0; i < m.positions.size(); ++i)
        if (!finite(m.positions[i])) return "vertex " + std::to_string(i) + " is not finite (NaN or infinite)";
    for (size_t f = 0; f < m.triangles.size(); ++f)
        for (int k = 0; k < 3; ++k)
            if (m.triangles[f][k] >= m.positions.size())
                return "face " + std::to_string(f) + " names vertex " + std::to_string(m.triangles[f][k]) + " of " +
                       std::to_string(m.positions.size());
    if (m.normals.size() != m.positions.size()) return "the mesh has " + std::to_string(m.normals.size()) + " normals for " + std::to_string(m.positions.size()) + " vertices";
    for (const auto* attribute : {&m.uvt, &m.medial})
        if (!attribute->empty() && attribute->size() != m.positions.size())
            return "a per-vertex attribute has " + std::to_string(attribute->size()) + " values for " + std::to_string(m.positions.size()) + " vertices";
    for (size_t i = 0; i < m.uvt.size(); ++i)
        if (!finite(m.uvt[i])) return "the (u, v, t) of vertex " + std::to_string(i) + " is not finite";
    return std::nullopt;
}

std::shared_ptr<const GpuMesh> uploadMesh(const Mesh& m)
{
    auto g = std::make_shared<GpuMesh>();
    g->positions = bufferOf(m.positions);
    g->normals = bufferOf(m.normals);
    g->indices = bufferOf(m.triangles);
    g->indexCount = static_cast<int>(3 * m.triangles.size());
    g->vertices.attribute(kPositionAttribute, g->positions, 3);
    g->vertices.attribute(kNormalAttribute, g->normals, 3);
    g->hasUvt = !m.uvt.empty();
    g->hasMedial = !m.medial.empty();
    if (g->hasUvt) {
        g->uvt = bufferOf(m.uvt);
        g->vertices.attribute(kUvtAttribute, g->uvt, 3);
    } else {
        g->vertices.constant(kUvtAttribute, glm::vec4(0, 0, 0, 1));
    }
    if (g->hasMedial) {
        g->medial = bufferOf(m.medial);
        g->vertices.attribute(kMedialAttribute, g->medial, 3);
    } else {
        g->vertices.constant(kMedialAttribute, glm::vec4(0, 0, 0, 1));
    }
    g->vertices.indices(g->indices);
    return g;
}

}  // namespace mgr
