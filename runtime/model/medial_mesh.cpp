#include "runtime/model/medial_mesh.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace mgr {
namespace {

// One grid node's spoke, with how far inside its triangle it was found (the best wins where
// triangles share an edge).
struct Node {
    bool hit = false;
    float inset = -1.0f;
    Spoke spoke;
};

// Barycentric coordinates of p in the 2D triangle (a, b, c); nothing for a degenerate one.
bool barycentric(const glm::vec2& p, const glm::vec2& a, const glm::vec2& b, const glm::vec2& c, glm::vec3& l)
{
    const float det = (b.y - c.y) * (a.x - c.x) + (c.x - b.x) * (a.y - c.y);
    if (std::abs(det) < 1e-12f) return false;
    l.x = ((b.y - c.y) * (p.x - c.x) + (c.x - b.x) * (p.y - c.y)) / det;
    l.y = ((c.y - a.y) * (p.x - c.x) + (a.x - c.x) * (p.y - c.y)) / det;
    l.z = 1.0f - l.x - l.y;
    return true;
}

// The spoke at barycentric l of triangle tri: the medial point and the boundary point, where
// a vertex at t < 1 (an onion skin) is carried out along its spoke to t = 1.
Spoke spokeAt(const Mesh& mesh, const glm::uvec3& tri, const glm::vec3& l)
{
    glm::vec3 tail(0.0f), tip(0.0f);
    for (int j = 0; j < 3; ++j) {
        const glm::vec3& p = mesh.positions[tri[j]];
        const glm::vec3& m = mesh.medial[tri[j]];
        const float t = mesh.uvt[tri[j]].z;
        tail += l[j] * m;
        tip += l[j] * (t > 1e-3f ? m + (p - m) / t : p);
    }
    return {tail, tip};
}

void rasterize(const Mesh& mesh, const glm::uvec3& tri, const MeshGrid& grid, std::vector<Node>& nodes)
{
    glm::vec2 uv[3];
    for (int j = 0; j < 3; ++j) uv[j] = glm::vec2(mesh.uvt[tri[j]]);
    // A triangle across v's seam: its vertices near v = 0 go round to v = 1.
    const float lo = std::min({uv[0].y, uv[1].y, uv[2].y}), hi = std::max({uv[0].y, uv[1].y, uv[2].y});
    if (hi - lo > 0.5f)
        for (auto& p : uv)
            if (p.y < 0.5f) p.y += 1.0f;
    const glm::vec2 mn = glm::min(uv[0], glm::min(uv[1], uv[2])), mx = glm::max(uv[0], glm::max(uv[1], uv[2]));
    const float eps = 1e-4f;
    const int i0 = std::max(0, static_cast<int>(std::ceil((mn.x - eps) * (grid.rows - 1)))),
              i1 = std::min(grid.rows - 1, static_cast<int>(std::floor((mx.x + eps) * (grid.rows - 1))));
    const int k0 = static_cast<int>(std::ceil((mn.y - eps) * grid.around)), k1 = static_cast<int>(std::floor((mx.y + eps) * grid.around));
    for (int i = i0; i <= i1; ++i)
        for (int k = k0; k <= k1; ++k) {
            const glm::vec2 p(static_cast<float>(i) / static_cast<float>(grid.rows - 1), static_cast<float>(k) / static_cast<float>(grid.around));
            glm::vec3 l;
            if (!barycentric(p, uv[0], uv[1], uv[2], l)) continue;
            const float inset = std::min({l.x, l.y, l.z});
            Node& n = nodes[static_cast<size_t>(i * grid.around + ((k % grid.around) + grid.around) % grid.around)];
            if (inset < -eps || inset <= n.inset) continue;
            n = {true, inset, spokeAt(mesh, tri, l)};
        }
}

// A node the mesh's (u, v) left uncovered takes the nearest covered node of its row (around
// the ring), else of the nearest row that has one.
void fill(std::vector<Node>& nodes, const MeshGrid& grid)
{
    auto nearestInRow = [&](int i, int k) -> const Node* {
        for (int d = 1; d <= grid.around / 2; ++d)
            for (int s : {-1, 1}) {
                const Node& n = nodes[static_cast<size_t>(i * grid.around + ((k + s * d) % grid.around + grid.around) % grid.around)];
                if (n.hit) return &n;
            }
        return nullptr;
    };
    std::vector<Node> filled = nodes;
    for (int i = 0; i < grid.rows; ++i)
        for (int k = 0; k < grid.around; ++k) {
            Node& n = filled[static_cast<size_t>(i * grid.around + k)];
            if (n.hit) continue;
            for (int d = 0; d < grid.rows && !n.hit; ++d)
                for (int r : {i - d, i + d}) {
                    if (r < 0 || r >= grid.rows) continue;
                    const Node& same = nodes[static_cast<size_t>(r * grid.around + k)];
                    const Node* near = same.hit ? &same : nearestInRow(r, k);
                    if (near) {
                        n.spoke = near->spoke;
                        n.hit = true;
                        break;
                    }
                }
        }
    nodes = std::move(filled);
}

}  // namespace

MedialModel medialFromMesh(const Mesh& mesh, MedialKind kind, const MeshGrid& grid)
{
    const size_t n = mesh.positions.size();
    if (mesh.uvt.size() != n) throw std::invalid_argument("the mesh carries no (u, v, t) per vertex (a BYU file's -uvt sidecar, or a medial surface)");
    if (mesh.medial.size() != n) throw std::invalid_argument("the mesh carries no medial positions per vertex (a BYU file's -mpos sidecar)");
    if (grid.rows < 3 || grid.around < 4) throw std::invalid_argument("a model needs at least 3 rows and 4 spokes around");
    for (const glm::vec3& c : mesh.uvt)
        if (!(c.x >= -0.01f && c.x <= 1.01f && c.y >= -0.01f && c.y <= 1.01f && c.z >= 0.0f && c.z <= 2.0f))
            throw std::invalid_argument("a vertex's (u, v, t) is (" + std::to_string(c.x) + ", " + std::to_string(c.y) + ", " + std::to_string(c.z) +
                                        "): u and v run 0 to 1, t 0 to 2");
    std::vector<Node> nodes(static_cast<size_t>(grid.rows * grid.around));
    for (const glm::uvec3& tri : mesh.triangles) rasterize(mesh, tri, grid, nodes);
    const auto covered = std::count_if(nodes.begin(), nodes.end(), [](const Node& x) { return x.hit; });
    if (covered < static_cast<long>(nodes.size()) / 2) {
        std::ostringstream text;
        text << "the mesh's (u, v) cover " << 100 * covered / static_cast<long>(nodes.size()) << " % of the model's " << grid.rows << " x " << grid.around
             << " spokes (at least half are needed): is it one object's surface, u and v from 0 to 1?";
        throw std::invalid_argument(text.str());
    }
    fill(nodes, grid);
    MedialModel model;
    model.kind = kind;
    model.grid = {grid.rows, kind == MedialKind::Slab ? std::max(2, (grid.around - 6) / 2) : 1};
    for (int i = 0; i < grid.rows; ++i) {
        MedialRow row;
        row.u = static_cast<float>(i) / static_cast<float>(grid.rows - 1);
        for (int k = 0; k < grid.around; ++k) row.spokes.push_back(nodes[static_cast<size_t>(i * grid.around + k)].spoke);
        model.rows.push_back(std::move(row));
    }
    std::ostringstream note;
    note << "from a mesh's (u, v, t): " << 100 * covered / static_cast<long>(nodes.size()) << " % of the spokes hit, the rest filled from their neighbours";
    model.note = note.str();
    return model;
}

}  // namespace mgr
