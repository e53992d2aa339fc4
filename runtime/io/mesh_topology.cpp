// Triangle topology: consistent winding (orientTriangles), closedness (isClosed) and closing
// holes (closeHoles), from sorted half-edges.
#include "runtime/io/mesh_io.h"

#include <algorithm>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

namespace mgr {

// Orientation: triangles meet along undirected edges; two triangles that agree traverse their
// shared edge in opposite directions.

namespace {
struct HalfEdge {
    std::uint64_t key;       // (min vertex << 32) | max vertex
    std::uint32_t triangle;
    bool forward;            // traversed from min to max
};

std::vector<HalfEdge> halfEdges(const Mesh& m)
{
    std::vector<HalfEdge> edges;
    edges.reserve(m.triangles.size() * 3);
    for (std::uint32_t t = 0; t < m.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = m.triangles[t][k], b = m.triangles[t][(k + 1) % 3];
            edges.push_back({(std::uint64_t{std::min(a, b)} << 32) | std::max(a, b), t, a < b});
        }
    std::sort(edges.begin(), edges.end(), [](const HalfEdge& x, const HalfEdge& y) { return x.key < y.key; });
    return edges;
}

// Six times the signed volume the triangles enclose, measured from `origin` (for precision).
double signedVolume6(const Mesh& m, const std::vector<std::uint32_t>& triangles, const glm::dvec3& origin)
{
    double v = 0;
    for (std::uint32_t t : triangles) {
        const glm::dvec3 a = glm::dvec3(m.positions[m.triangles[t].x]) - origin;
        const glm::dvec3 b = glm::dvec3(m.positions[m.triangles[t].y]) - origin;
        const glm::dvec3 c = glm::dvec3(m.positions[m.triangles[t].z]) - origin;
        v += glm::dot(a, glm::cross(b, c));
    }
    return v;
}
}  // namespace

bool isClosed(const Mesh& mesh)
{
    const auto edges = halfEdges(mesh);
    for (std::size_t i = 0; i < edges.size();) {
        std::size_t j = i;
        while (j < edges.size() && edges[j].key == edges[i].key) ++j;
        if (j - i != 2) return false;
        i = j;
    }
    return !edges.empty();
}

namespace {
// Triangles that share an edge with exactly one other triangle, and whether the pair disagrees;
// a triangle with an edge used once or more than twice touches a boundary.
struct Adjacency {
    std::vector<std::vector<std::pair<std::uint32_t, bool>>> neighbours;
    std::vector<bool> boundary;
};

Adjacency adjacency(const Mesh& mesh)
{
    Adjacency a;
    a.neighbours.resize(mesh.triangles.size());
    a.boundary.assign(mesh.triangles.size(), false);
    const auto edges = halfEdges(mesh);
    for (std::size_t i = 0; i < edges.size();) {
        std::size_t j = i;
        while (j < edges.size() && edges[j].key == edges[i].key) ++j;
        if (j - i == 2) {
            const bool disagree = edges[i].forward == edges[i + 1].forward;
            a.neighbours[edges[i].triangle].push_back({edges[i + 1].triangle, disagree});
            a.neighbours[edges[i + 1].triangle].push_back({edges[i].triangle, disagree});
        } else {
            for (std::size_t k = i; k < j; ++k) a.boundary[edges[k].triangle] = true;
        }
        i = j;
    }
    return a;
}

// The connected piece around `seed`, breadth-first, with `flip` set (0 or 1) for each of its
// triangles so that they agree with the seed's winding. A non-orientable piece keeps the first
// choice made for each triangle. Returns the piece and whether it is closed.
std::pair<std::vector<std::uint32_t>, bool> orientPiece(const Adjacency& a, std::uint32_t seed, std::vector<signed char>& flip)
{
    std::vector<std::uint32_t> piece{seed};
    flip[seed] = 0;
    bool closed = true;
    for (std::size_t q = 0; q < piece.size(); ++q) {
        const std::uint32_t t = piece[q];
        closed = closed && !a.boundary[t];
        for (const auto& [u, disagree] : a.neighbours[t])
            if (flip[u] < 0) {
                flip[u] = static_cast<signed char>(flip[t] ^ (disagree ? 1 : 0));
                piece.push_back(u);
            }
    }
    return {piece, closed};
}
}  // namespace

std::size_t orientTriangles(Mesh& mesh)
{
    const Adjacency a = adjacency(mesh);
    std::vector<signed char> flip(mesh.triangles.size(), -1);  // -1: not reached yet
    std::size_t flipped = 0;
    // Each piece starts from its first triangle in file order.
    for (std::uint32_t seed = 0; seed < mesh.triangles.size(); ++seed) {
        if (flip[seed] >= 0) continue;
        const auto [piece, closed] = orientPiece(a, seed, flip);
        for (std::uint32_t t : piece)
            if (flip[t]) std::swap(mesh.triangles[t].y, mesh.triangles[t].z);
        // A closed piece faces out when it encloses a positive volume. (A cavity inside another
        // piece would be turned outward too; the seed's shapes have none.)
        const bool inward = closed && signedVolume6(mesh, piece, mesh.positions[mesh.triangles[seed].x]) < 0;
        for (std::uint32_t t : piece) {
            if (inward) {
                std::swap(mesh.triangles[t].y, mesh.triangles[t].z);
                flip[t] = static_cast<signed char>(!flip[t]);
            }
            flipped += flip[t] ? 1 : 0;
        }
    }
    return flipped;
}

namespace {
// The edges used by one triangle only, directed as that triangle traverses them.
std::multimap<std::uint32_t, std::uint32_t> boundaryEdges(const Mesh& mesh)
{
    std::multimap<std::uint32_t, std::uint32_t> next;  // from vertex -> to vertex
    const auto edges = halfEdges(mesh);
    for (std::size_t i = 0; i < edges.size();) {
        std::size_t j = i;
        while (j < edges.size() && edges[j].key == edges[i].key) ++j;
        if (j - i == 1) {
            const auto lo = static_cast<std::uint32_t>(edges[i].key >> 32), hi = static_cast<std::uint32_t>(edges[i].key);
            if (edges[i].forward) next.emplace(lo, hi);
            else next.emplace(hi, lo);
        }
        i = j;
    }
    return next;
}

// One loop of boundary edges from `start`, taking each edge out of `next`; empty where the
// walk comes to a vertex with no edge left before it is back (the boundary is not a loop).
std::vector<std::uint32_t> takeLoop(std::multimap<std::uint32_t, std::uint32_t>& next, std::uint32_t start)
{
    std::vector<std::uint32_t> loop{start};
    std::uint32_t at = start;
    const std::size_t edges = next.size();
    for (std::size_t taken = 0; taken < edges; ++taken) {
        const auto it = next.find(at);
        if (it == next.end()) return {};
        at = it->second;
        next.erase(it);
        if (at == start) return loop;
        loop.push_back(at);
    }
    return {};
}

template <class T> T meanOver(const std::vector<T>& values, const std::vector<std::uint32_t>& loop)
{
    T sum(0.0f);
    for (std::uint32_t v : loop) sum += values[v];
    return sum / static_cast<float>(loop.size());
}

// Fans the loop from a new vertex at its centroid, wound against the boundary's triangles (so
// that the two agree along each edge); its attributes are the loop's means.
void fanLoop(Mesh& mesh, const std::vector<std::uint32_t>& loop, const glm::vec3& meshCentre)
{
    const auto centre = static_cast<std::uint32_t>(mesh.positions.size());
    const glm::vec3 c = meanOver(mesh.positions, loop);
    glm::vec3 normal(0.0f);
    for (std::size_t k = 0; k < loop.size(); ++k) {
        const std::uint32_t a = loop[k], b = loop[(k + 1) % loop.size()];
        mesh.triangles.push_back({b, a, centre});
        normal += glm::cross(mesh.positions[a] - mesh.positions[b], c - mesh.positions[b]);
    }
    mesh.positions.push_back(c);
    const float n = glm::length(normal);
    normal = n > 0.0f ? normal / n : glm::vec3(0.0f, 0.0f, 1.0f);
    if (glm::dot(normal, c - meshCentre) < 0.0f) normal = -normal;  // a lid faces away from the rest
    if (!mesh.normals.empty()) mesh.normals.push_back(normal);
    if (!mesh.uvt.empty()) mesh.uvt.push_back(meanOver(mesh.uvt, loop));
    if (!mesh.medial.empty()) mesh.medial.push_back(meanOver(mesh.medial, loop));
}
}  // namespace

std::size_t closeHoles(Mesh& mesh)
{
    auto next = boundaryEdges(mesh);
    const glm::vec3 meshCentre = 0.5f * (mesh.boundsMin() + mesh.boundsMax());
    std::size_t closed = 0;
    while (!next.empty()) {
        const std::vector<std::uint32_t> loop = takeLoop(next, next.begin()->first);
        if (loop.size() < 3) continue;  // two triangles folded onto one edge pair, or no loop
        fanLoop(mesh, loop, meshCentre);
        ++closed;
    }
    return closed;
}

}  // namespace mgr
