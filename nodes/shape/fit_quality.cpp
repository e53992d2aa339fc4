#include "nodes/shape/fit_quality.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <future>
#include <numeric>
#include <unordered_map>

#include "nodes/shape/label_surface.h"
#include "runtime/engine/scene_error.h"
#include "runtime/model/catalog.h"
#include "runtime/model/x2u.h"

namespace mgr {

namespace {

// Ericson, Real-Time Collision Detection 5.1.5: the closest point of triangle abc to p.
glm::vec3 closestOnTriangle(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c)
{
    const glm::vec3 ab = b - a, ac = c - a, ap = p - a;
    const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0 && d2 <= 0) return a;
    const glm::vec3 bp = p - b;
    const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) return b;
    const float vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
    const glm::vec3 cp = p - c;
    const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) return c;
    const float vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
    const float va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    const float denom = 1.0f / (va + vb + vc);
    return a + ab * (vb * denom) + ac * (vc * denom);
}

// Triangles bucketed by the cells their bounding boxes touch, for nearest-surface queries.
class TriangleGrid {
public:
    TriangleGrid(const Mesh& mesh, float cell) : mesh_(mesh), cell_(cell)
    {
        for (size_t t = 0; t < mesh.triangles.size(); ++t) {
            const auto& tri = mesh.triangles[t];
            glm::vec3 lo = mesh.positions[tri.x], hi = lo;
            for (int k = 1; k < 3; ++k) lo = glm::min(lo, mesh.positions[tri[k]]), hi = glm::max(hi, mesh.positions[tri[k]]);
            const glm::ivec3 a = cellOf(lo), b = cellOf(hi);
            for (int z = a.z; z <= b.z; ++z)
                for (int y = a.y; y <= b.y; ++y)
                    for (int x = a.x; x <= b.x; ++x) cells_[key({x, y, z})].push_back(t);
        }
    }

    float distance(const glm::vec3& p) const
    {
        const glm::ivec3 c = cellOf(p);
        float best = 1e30f;
        for (int r = 0; r < 6 && best > (r - 1) * cell_; ++r)
            for (int z = -r; z <= r; ++z)
                for (int y = -r; y <= r; ++y)
                    for (int x = -r; x <= r; ++x) {
                        if (std::max({std::abs(x), std::abs(y), std::abs(z)}) != r) continue;  // the shell only
                        const auto it = cells_.find(key(c + glm::ivec3(x, y, z)));
                        if (it == cells_.end()) continue;
                        for (size_t t : it->second) {
                            const auto& tri = mesh_.triangles[t];
                            const glm::vec3 q = closestOnTriangle(p, mesh_.positions[tri.x], mesh_.positions[tri.y],
                                                                  mesh_.positions[tri.z]);
                            best = std::min(best, glm::length(p - q));
                        }
                    }
        return best > 5 * cell_ ? everyTriangle(p) : best;  // far from the surface: shells cost more than all triangles
    }

    float everyTriangle(const glm::vec3& p) const
    {
        float best = 1e30f;
        for (const auto& tri : mesh_.triangles)
            best = std::min(best, glm::length(p - closestOnTriangle(p, mesh_.positions[tri.x], mesh_.positions[tri.y],
                                                                    mesh_.positions[tri.z])));
        return best;
    }

private:
    glm::ivec3 cellOf(const glm::vec3& p) const { return glm::ivec3(glm::floor(p / cell_)); }
    static std::int64_t key(const glm::ivec3& c)
    {
        return (static_cast<std::int64_t>(c.x + 1048576) << 42) | (static_cast<std::int64_t>(c.y + 1048576) << 21) |
               static_cast<std::int64_t>(c.z + 1048576);
    }
    const Mesh& mesh_;
    float cell_;
    std::unordered_map<std::int64_t, std::vector<size_t>> cells_;
};

// Every distance from `points` to `mesh`, in voxels.
void distances(const std::vector<glm::vec3>& points, const Mesh& mesh, float voxel, std::vector<float>& out)
{
    const TriangleGrid grid(mesh, 2.0f * voxel);
    const size_t stride = std::max<size_t>(1, points.size() / 40000);  // evenly, at most 40 000 a side
    for (size_t i = 0; i < points.size(); i += stride) out.push_back(grid.distance(points[i]) / voxel);
}

// The label's bounding box grown by `margin` voxels, on the label's own grid.
Geometry aroundLabel(const Labels& labels, int value, int margin)
{
    const Geometry& g = labels.geometry;
    glm::ivec3 lo(g.size), hi(-1);
    for (int k = 0; k < g.size.z; ++k)
        for (int j = 0; j < g.size.y; ++j)
            for (int i = 0; i < g.size.x; ++i)
                if (labels.at(labels.index(i, j, k)) == value) lo = glm::min(lo, glm::ivec3(i, j, k)), hi = glm::max(hi, glm::ivec3(i, j, k));
    Geometry box = g;
    box.size = hi - lo + 1 + 2 * margin;
    box.origin = g.indexToWorld(glm::dvec3(lo - margin));
    return box;
}

// Dice and round trip on the label's grid: the model's own x2u (as the catalog builds it),
// against the label voxel by voxel, and back through the model.
void measureCoverage(const MedialModel& model, const Labels& labels, int value, FitQuality& q)
{
    const Geometry box = aroundLabel(labels, value, 3);
    X2UGrid grid(box);
    rasterize(model, 1, 4, grid);
    Labels objects;
    static_cast<Volume&>(objects) = Volume::allocate(box, ScalarType::U8);
    finish(grid, objects);
    const auto* x2u = grid.x2u.as<std::uint16_t>();
    size_t both = 0, modelVoxels = 0, labelVoxels = 0, back = 0;
    const double tolerance = 0.5 * q.voxel;
    for (int k = 0; k < box.size.z; ++k)
        for (int j = 0; j < box.size.y; ++j)
            for (int i = 0; i < box.size.x; ++i) {
                const size_t at = objects.index(i, j, k);
                const glm::dvec3 x = box.indexToWorld({i, j, k});
                const bool inLabel = labels.sampleNearest(x) == value;
                const bool inModel = objects.as<std::uint8_t>()[at] != 0;
                labelVoxels += inLabel, modelVoxels += inModel, both += inLabel && inModel;
                if (!inModel) continue;
                const float u = x2u[4 * at] / kCatalogScale;
                const glm::vec2 vt = unsplitMapping(x2u[4 * at + 1] / kCatalogScale, x2u[4 * at + 2] / kCatalogScale);
                back += glm::length(glm::dvec3(model.at(u, vt.x, vt.y)) - x) <= tolerance;
            }
    q.dice = labelVoxels + modelVoxels ? 2.0 * static_cast<double>(both) / static_cast<double>(labelVoxels + modelVoxels) : 0.0;
    q.roundTrip = modelVoxels ? static_cast<double>(back) / static_cast<double>(modelVoxels) : 0.0;
}

// Möller-Trumbore: whether the open segment pq passes through the inside of triangle abc, at
// more than `near` of its length from either end.
bool segmentCrosses(const glm::dvec3& p, const glm::dvec3& q, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                    double near = 1e-6)
{
    const glm::dvec3 e1 = b - a, e2 = c - a, d = q - p, h = glm::cross(d, e2);
    const double det = glm::dot(e1, h);
    if (std::abs(det) < 1e-12) return false;
    const glm::dvec3 s = p - a, qs = glm::cross(s, e1);
    const double u = glm::dot(s, h) / det, v = glm::dot(d, qs) / det, t = glm::dot(e2, qs) / det;
    const double in = 1e-6;
    return u > in && v > in && u + v < 1 - in && t > near && t < 1 - near;
}

// Whether all of triangle a lies clearly on one side of triangle b's plane: then neither can
// cross the other.
bool oneSide(const std::array<glm::dvec3, 3>& a, const std::array<glm::dvec3, 3>& b)
{
    const glm::dvec3 n = glm::cross(b[1] - b[0], b[2] - b[0]);
    double scale = 0;
    for (const auto& p : a) scale = std::max(scale, glm::length(p - b[0]));
    const double margin = 1e-9 * glm::length(n) * scale;
    const double d0 = glm::dot(n, a[0] - b[0]), d1 = glm::dot(n, a[1] - b[0]), d2 = glm::dot(n, a[2] - b[0]);
    return (d0 > margin && d1 > margin && d2 > margin) || (d0 < -margin && d1 < -margin && d2 < -margin);
}

// Whether two triangles that share no corner intersect: an edge of one crosses the other.
bool trianglesCross(const std::array<glm::dvec3, 3>& a, const std::array<glm::dvec3, 3>& b)
{
    if (oneSide(a, b) || oneSide(b, a)) return false;
    for (int k = 0; k < 3; ++k)
        if (segmentCrosses(a[k], a[(k + 1) % 3], b[0], b[1], b[2]) || segmentCrosses(b[k], b[(k + 1) % 3], a[0], a[1], a[2]))
            return true;
    return false;
}

}  // namespace

double windingNumber(const Mesh& m, const glm::dvec3& p)
{
    double sum = 0;
    for (const auto& t : m.triangles) {
        const glm::dvec3 a = glm::dvec3(m.positions[t.x]) - p, b = glm::dvec3(m.positions[t.y]) - p,
                         c = glm::dvec3(m.positions[t.z]) - p;
        const double la = glm::length(a), lb = glm::length(b), lc = glm::length(c);
        const double numerator = glm::dot(a, glm::cross(b, c));
        const double denominator = la * lb * lc + glm::dot(a, b) * lc + glm::dot(b, c) * la + glm::dot(c, a) * lb;
        sum += 2.0 * std::atan2(numerator, denominator);
    }
    return sum / (4.0 * 3.14159265358979323846);
}

namespace {

// Whether a mesh is closed: its corners welded where they lie within rounding of each other
// (a model's end cap, one point evaluated from many spokes), every edge is run as often one way
// as the other (faces of no area count for nothing either way).
bool isClosed(const Mesh& m)
{
    std::vector<unsigned> weld(m.positions.size());  // each corner's link toward its group's first
    std::iota(weld.begin(), weld.end(), 0u);
    auto root = [&](unsigned a) {
        while (weld[a] != a) a = weld[a] = weld[weld[a]];
        return a;
    };
    {
        glm::vec3 lo(1e30f), hi(-1e30f);
        for (const auto& p : m.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
        const float near = 1e-6f * glm::length(hi - lo) + 1e-6f;
        std::vector<unsigned> order(m.positions.size());
        std::iota(order.begin(), order.end(), 0u);
        std::sort(order.begin(), order.end(), [&](unsigned a, unsigned b) { return m.positions[a].x < m.positions[b].x; });
        for (size_t i = 0; i < order.size(); ++i)
            for (size_t j = i + 1; j < order.size() && m.positions[order[j]].x - m.positions[order[i]].x <= near; ++j) {
                const glm::vec3 d = glm::abs(m.positions[order[j]] - m.positions[order[i]]);
                if (d.y <= near && d.z <= near) weld[root(order[j])] = root(order[i]);
            }
    }
    std::vector<std::pair<unsigned, unsigned>> forward, backward;
    for (const auto& t : m.triangles)
        for (int c = 0; c < 3; ++c) {
            const unsigned a = root(t[c]), b = root(t[(c + 1) % 3]);
            if (a != b) forward.emplace_back(a, b), backward.emplace_back(b, a);
        }
    std::sort(forward.begin(), forward.end());
    std::sort(backward.begin(), backward.end());
    return forward == backward;
}

}  // namespace

WindingQuery::WindingQuery(const Mesh& surface) : mesh_(surface), closed_(isClosed(surface))
{
    boxes_.resize(surface.triangles.size());
    std::vector<size_t> items(boxes_.size());
    Box all{glm::dvec3(1e30), glm::dvec3(-1e30)};
    for (size_t f = 0; f < boxes_.size(); ++f) {
        const auto& t = surface.triangles[f];
        const glm::dvec3 a(surface.positions[t.x]), b(surface.positions[t.y]), c(surface.positions[t.z]);
        boxes_[f] = {glm::min(a, glm::min(b, c)), glm::max(a, glm::max(b, c))};
        all.lo = glm::min(all.lo, boxes_[f].lo), all.hi = glm::max(all.hi, boxes_[f].hi);
        items[f] = f;
    }
    reach_ = boxes_.empty() ? 0.0 : 2.0 * glm::length(all.hi - all.lo) + 1.0;
    tree_ = std::make_unique<BoxTree>(boxes_, std::move(items));
}

WindingQuery::~WindingQuery() = default;

double WindingQuery::at(const glm::dvec3& p) const
{
    if (!closed_) return windingNumber(mesh_, p);
    // Three directions no grid or axis of a model lines up with.
    static const std::array<glm::dvec3, 3> rays{glm::normalize(glm::dvec3(0.5773, 0.6019, 0.5519)),
                                                glm::normalize(glm::dvec3(-0.7071, 0.3127, 0.6344)),
                                                glm::normalize(glm::dvec3(0.2113, -0.8660, 0.4533))};
    std::array<int, 3> counts{};
    for (size_t r = 0; r < rays.size(); ++r) {
        const glm::dvec3 q = p + reach_ * rays[r];
        tree_->along(p, q, [&](size_t f) {
            const auto& t = mesh_.triangles[f];
            const glm::dvec3 a(mesh_.positions[t.x]), b(mesh_.positions[t.y]), c(mesh_.positions[t.z]);
            if (segmentCrosses(p, q, a, b, c, 0.0)) counts[r] += glm::dot(glm::cross(b - a, c - a), rays[r]) > 0 ? 1 : -1;
        });
    }
    std::sort(counts.begin(), counts.end());
    return counts[1];
}

std::vector<std::uint8_t> surfaceDefects(const Mesh& m)
{
    std::vector<std::uint8_t> out(m.triangles.size(), 0);
    double area = 0;
    for (const auto& t : m.triangles)
        area += 0.5 * glm::length(glm::cross(glm::dvec3(m.positions[t.y] - m.positions[t.x]), glm::dvec3(m.positions[t.z] - m.positions[t.x])));
    const double mean = area / static_cast<double>(std::max<size_t>(1, m.triangles.size())), tiny = 1e-4 * mean;
    const bool medial = m.medial.size() == m.positions.size();
    std::vector<std::array<glm::dvec3, 3>> faces(m.triangles.size());
    std::vector<bool> usable(m.triangles.size(), false);
    for (size_t f = 0; f < m.triangles.size(); ++f) {
        glm::dvec3 spoke(0);
        for (int c = 0; c < 3; ++c) {
            const unsigned v = m.triangles[f][c];
            faces[f][static_cast<size_t>(c)] = glm::dvec3(m.positions[v]);
            if (medial) spoke += glm::dvec3(m.positions[v] - m.medial[v]);
        }
        const glm::dvec3 n = glm::cross(faces[f][1] - faces[f][0], faces[f][2] - faces[f][0]);
        if (!(0.5 * glm::length(n) > tiny)) continue;  // a cap's point, a crest fan's shared tail
        usable[f] = true;
        // Turned over: facing the medial locus. At caps and crests the spokes run along the
        // surface, where the sign of n . spoke is noise; a face turned over faces its spokes.
        if (medial && glm::length(spoke) > 0 && glm::dot(glm::normalize(n), glm::normalize(spoke)) < -0.25) out[f] = 1;
    }
    // Crossings: every pair of usable faces whose boxes overlap and that share no corner.
    std::vector<Box> boxes(faces.size());
    std::vector<size_t> listed;
    for (size_t f = 0; f < faces.size(); ++f) {
        if (!usable[f]) continue;
        listed.push_back(f);
        boxes[f] = {faces[f][0], faces[f][0]};
        for (const auto& p : faces[f]) boxes[f].lo = glm::min(boxes[f].lo, p), boxes[f].hi = glm::max(boxes[f].hi, p);
    }
    const double near = std::pow(1e-3 * std::sqrt(mean), 2.0);
    auto shareCorner = [&](size_t f, size_t g) {
        for (int c = 0; c < 3; ++c)
            for (int d = 0; d < 3; ++d)
                if (m.triangles[f][c] == m.triangles[g][d]) return true;
        for (const auto& p : faces[f])
            for (const auto& q : faces[g])
                if (glm::dot(p - q, p - q) <= near) return true;  // one point, but for rounding
        return false;
    };
    BoxTree(boxes, std::move(listed)).pairs([&](size_t f, size_t g) {
        if ((out[f] && out[g]) || shareCorner(f, g) || !trianglesCross(faces[f], faces[g])) return;
        out[f] = 1, out[g] = 1;
    });
    return out;
}

double foldedShare(const Mesh& m, float epsilon) { return foldedShare(m, surfaceDefects(m), epsilon); }

double foldedShare(const Mesh& m, const std::vector<std::uint8_t>& defects, float epsilon)
{
    const WindingQuery winding(m);
    auto areaOf = [&](size_t f) {
        const auto& t = m.triangles[f];
        return 0.5 * glm::length(glm::cross(glm::dvec3(m.positions[t.y] - m.positions[t.x]), glm::dvec3(m.positions[t.z] - m.positions[t.x])));
    };
    double total = 0, exact = 0;
    for (size_t f = 0; f < m.triangles.size(); ++f) total += areaOf(f), exact += defects[f] ? areaOf(f) : 0.0;
    if (!(total > 0)) return 0.0;
    // Winding-number probes for what neither test sees, on at most 600 faces evenly taken by
    // index (the share settles long before): a face whose outside lies inside, or whose inside
    // lies outside.
    const size_t stride = std::max<size_t>(1, m.triangles.size() / 600);
    double sampled = 0, probed = 0;
    for (size_t f = 0; f < m.triangles.size(); f += stride) {
        const auto& t = m.triangles[f];
        const glm::dvec3 a(m.positions[t.x]), b(m.positions[t.y]), c(m.positions[t.z]);
        const glm::dvec3 n = glm::cross(b - a, c - a);
        const double area = 0.5 * glm::length(n);
        if (!(area > 1e-12)) continue;  // the end caps' points
        sampled += area;
        if (defects[f]) continue;
        // No farther in than a third of the way to the medial locus: a thin crest or an end
        // cap is thinner than epsilon, and an offset through it would be no fold.
        double depth = epsilon;
        if (m.medial.size() == m.positions.size())
            for (const auto v : {t.x, t.y, t.z}) depth = std::min(depth, glm::length(glm::dvec3(m.positions[v] - m.medial[v])) / 3.0);
        depth = std::max(depth, 1e-3 * double(epsilon));
        const glm::dvec3 centre = (a + b + c) / 3.0, unit = n / (2.0 * area);
        const bool outsideIsOut = winding.at(centre + double(epsilon) * unit) < 0.5;
        const bool insideIsIn = winding.at(centre - depth * unit) > 0.5;
        if (!outsideIsOut || !insideIsIn) probed += area;
    }
    return std::min(1.0, exact / total + (sampled > 0 ? probed / sampled : 0.0));
}

namespace {

// The Jacobian det(dx/da, dx/db, dx/dt) of the cell map x(a, b, t) = mix(bilinear tails,
// bilinear tips, t) at a few interior points and depths of every dense cell, each with the
// model's cell (row, spoke) it lies in; and the size below which a sample has no sign (a cap's
// point, a crest fan's shared tail: degenerate, not folded).
struct Jacobians {
    std::vector<double> dets;
    std::vector<int> cell;  // (row * spokes + spoke) of the model's grid
    double tiny = 0;
    int majority = 1;       // the model's orientation: +1 or -1
};

Jacobians jacobians(const MedialModel::Dense& d, int spokes, int density)
{
    Jacobians out;
    for (int i = 0; i + 1 < d.rows; ++i)
        for (int k = 0; k < d.around; ++k) {
            const int k1 = (k + 1) % d.around;
            // Tails and tips bilinear over the cell, x = mix(tail, tip, t): its derivatives exactly.
            const glm::dvec3 t00(d.tail(i, k)), t01(d.tail(i, k1)), t10(d.tail(i + 1, k)), t11(d.tail(i + 1, k1));
            const glm::dvec3 p00(d.tip(i, k)), p01(d.tip(i, k1)), p10(d.tip(i + 1, k)), p11(d.tip(i + 1, k1));
            const int cell = (i / density) * spokes + (k / density);
            for (const double a : {0.25, 0.75})
                for (const double b : {0.25, 0.75}) {
                    const glm::dvec3 tail = glm::mix(glm::mix(t00, t01, b), glm::mix(t10, t11, b), a);
                    const glm::dvec3 tip = glm::mix(glm::mix(p00, p01, b), glm::mix(p10, p11, b), a);
                    const glm::dvec3 tailA = glm::mix(t10, t11, b) - glm::mix(t00, t01, b), tipA = glm::mix(p10, p11, b) - glm::mix(p00, p01, b);
                    const glm::dvec3 tailB = glm::mix(t01 - t00, t11 - t10, a), tipB = glm::mix(p01 - p00, p11 - p10, a);
                    for (const double t : {0.1, 0.55, 1.0}) {
                        out.dets.push_back(glm::dot(glm::mix(tailA, tipA, t), glm::cross(glm::mix(tailB, tipB, t), tip - tail)));
                        out.cell.push_back(cell);
                    }
                }
        }
    if (out.dets.empty()) return out;
    std::vector<double> sizes;
    for (double v : out.dets) sizes.push_back(std::abs(v));
    std::nth_element(sizes.begin(), sizes.begin() + static_cast<long>(sizes.size() / 2), sizes.end());
    out.tiny = 1e-3 * sizes[sizes.size() / 2];
    size_t positive = 0, negative = 0;
    for (double v : out.dets) positive += v > out.tiny, negative += v < -out.tiny;
    out.majority = positive >= negative ? 1 : -1;
    return out;
}

}  // namespace

double mapFoldShare(const MedialModel& model, int density)
{
    const Jacobians j = jacobians(model.dense(density), model.spokesPerRow(), density);
    size_t signed_ = 0, minority = 0;
    for (double v : j.dets) {
        if (std::abs(v) <= j.tiny) continue;
        ++signed_;
        minority += (v > 0 ? 1 : -1) != j.majority;
    }
    return signed_ ? static_cast<double>(minority) / static_cast<double>(signed_) : 0.0;
}

std::vector<std::uint8_t> foldedCells(const MedialModel& model, int density)
{
    std::vector<std::uint8_t> out(model.rows.size() > 0 ? (model.rows.size() - 1) * static_cast<size_t>(model.spokesPerRow()) : 0, 0);
    const MedialModel::Dense d = model.dense(density);
    const Jacobians j = jacobians(d, model.spokesPerRow(), density);
    for (size_t s = 0; s < j.dets.size(); ++s)
        if (std::abs(j.dets[s]) > j.tiny && (j.dets[s] > 0 ? 1 : -1) != j.majority) out[static_cast<size_t>(j.cell[s])] = 1;
    // What the samples can miss between them: boundary faces turned over or crossing.
    const std::vector<std::uint8_t> faces = surfaceDefects(MedialModel::surface(d, 1.0f));
    for (size_t f = 0; f < faces.size(); ++f) {
        const int vertex = static_cast<int>(f / 2), row = vertex / d.around / density, k = vertex % d.around;
        if (faces[f]) out[static_cast<size_t>(row * model.spokesPerRow() + k / density)] = 1;
    }
    return out;
}

CurveMeasure medialCurves(const MedialModel& model)
{
    CurveMeasure out;
    const int spokes = model.spokesPerRow();
    for (int k = 0; k < spokes; ++k) {
        double length = 0, turning = 0;
        glm::dvec3 previous(0.0);
        for (size_t i = 1; i < model.rows.size(); ++i) {
            const glm::dvec3 a(model.rows[i - 1].spokes[static_cast<size_t>(k)].tail), b(model.rows[i].spokes[static_cast<size_t>(k)].tail);
            const double l = glm::length(b - a);
            if (!(l > 1e-6)) continue;  // rows that share a point
            length += l;
            const glm::dvec3 d = (b - a) / l;
            if (glm::length(previous) > 0) turning += std::acos(std::clamp(glm::dot(previous, d), -1.0, 1.0));
            previous = d;
        }
        out.length = std::max(out.length, length);
        out.turning = std::max(out.turning, turning * 180.0 / 3.14159265358979323846);
    }
    return out;
}

FitQuality measureQuality(const MedialModel& model, const Labels& labels, int value)
{
    const std::optional<Mesh> label = labelSurface(labels, value);
    if (!label) throw IoError("no voxel has the label " + std::to_string(value));
    const auto& g = labels.geometry;
    const float voxel = static_cast<float>(std::min({g.spacing.x, g.spacing.y, g.spacing.z}));
    FitQuality q;
    q.label = value;
    q.voxel = voxel;
    // Folds and coverage on a second thread while the distances are measured here.
    auto side = std::async(std::launch::async, [&] {
        q.folded = foldedShare(model.surface(1.0f, 2), 0.05f * voxel);
        q.mapFolds = mapFoldShare(model, 2);
        measureCoverage(model, labels, value, q);
    });
    const Mesh boundary = model.surface(1.0f, 4);
    std::vector<float> d;
    distances(label->positions, boundary, voxel, d);
    distances(boundary.positions, *label, voxel, d);
    side.get();
    std::sort(d.begin(), d.end());
    q.mean = std::accumulate(d.begin(), d.end(), 0.0) / static_cast<double>(d.size());
    q.p95 = d[std::min(d.size() - 1, static_cast<size_t>(0.95 * static_cast<double>(d.size())))];
    q.max = d.back();
    return q;
}

}  // namespace mgr
