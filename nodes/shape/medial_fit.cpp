#include "nodes/shape/medial_fit.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <unordered_map>

#include "runtime/engine/scene_error.h"

namespace mgr {

namespace {
constexpr float kPi = 3.14159265358979f;
}

LabelField::LabelField(const Volume& labels, int value) : labels_(labels), value_(value)
{
    const auto& g = labels.geometry;
    voxel_ = static_cast<float>(std::min({g.spacing.x, g.spacing.y, g.spacing.z}));
    reach_ = static_cast<float>(glm::length(glm::dvec3(g.size) * g.spacing));
}

float LabelField::at(const glm::vec3& world) const
{
    const auto& g = labels_.geometry;
    const glm::dvec3 p = g.worldToIndex(glm::dvec3(world));
    const glm::ivec3 lo = glm::ivec3(glm::floor(p));
    const glm::dvec3 f = p - glm::dvec3(lo);
    double sum = 0;
    for (int c = 0; c < 8; ++c) {
        const glm::ivec3 q = lo + glm::ivec3(c & 1, (c >> 1) & 1, (c >> 2) & 1);
        if (glm::any(glm::lessThan(q, glm::ivec3(0))) || glm::any(glm::greaterThanEqual(q, g.size))) continue;
        if (static_cast<int>(labels_.at(labels_.index(q.x, q.y, q.z))) != value_) continue;
        sum += (c & 1 ? f.x : 1 - f.x) * (c & 2 ? f.y : 1 - f.y) * (c & 4 ? f.z : 1 - f.z);
    }
    return static_cast<float>(sum);
}

float LabelField::toBoundary(const glm::vec3& from, const glm::vec3& dir) const
{
    if (at(from) < 0.5f) return 0.0f;
    const float step = 0.25f * voxel_;
    for (float t = 0; t < reach_; t += step) {
        if (at(from + (t + step) * dir) >= 0.5f) continue;
        float lo = t, hi = t + step;
        for (int i = 0; i < 10; ++i) {
            const float mid = 0.5f * (lo + hi);
            (at(from + mid * dir) >= 0.5f ? lo : hi) = mid;
        }
        return 0.5f * (lo + hi);
    }
    return reach_;
}

namespace {

// The label's voxel centres; above 200 000 of them, an even subsample (every n-th): the axes
// and the centre line do not need more, and a head's 2 million would take minutes.
std::vector<glm::vec3> insideVoxels(const LabelField& field)
{
    const Volume& v = field.volume();
    size_t count = 0;
    for (size_t i = 0; i < v.voxelCount(); ++i) count += static_cast<int>(v.at(i)) == field.value();
    const size_t stride = std::max<size_t>(1, count / 200000);
    std::vector<glm::vec3> out;
    const auto& s = v.geometry.size;
    size_t seen = 0;
    for (int k = 0; k < s.z; ++k)
        for (int j = 0; j < s.y; ++j)
            for (int i = 0; i < s.x; ++i)
                if (static_cast<int>(v.at(v.index(i, j, k))) == field.value() && seen++ % stride == 0)
                    out.push_back(glm::vec3(v.geometry.indexToWorld({i, j, k})));
    return out;
}

// Principal axes of a point set, largest variance first (Jacobi rotations on the covariance).
std::array<glm::vec3, 3> principalAxes(const std::vector<glm::vec3>& points, glm::vec3& mean)
{
    glm::dvec3 m(0.0);
    for (const auto& p : points) m += glm::dvec3(p);
    m /= static_cast<double>(points.size());
    double a[3][3] = {};
    for (const auto& p : points) {
        const glm::dvec3 d = glm::dvec3(p) - m;
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) a[r][c] += d[r] * d[c];
    }
    double e[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int sweep = 0; sweep < 50; ++sweep)
        for (int p = 0; p < 2; ++p)
            for (int q = p + 1; q < 3; ++q) {
                if (std::abs(a[p][q]) < 1e-12) continue;
                const double theta = 0.5 * std::atan2(2 * a[p][q], a[q][q] - a[p][p]);
                const double c = std::cos(theta), s = std::sin(theta);
                for (int k = 0; k < 3; ++k) {  // A = J^T A J, E = E J
                    const double akp = a[k][p], akq = a[k][q];
                    a[k][p] = c * akp - s * akq;
                    a[k][q] = s * akp + c * akq;
                }
                for (int k = 0; k < 3; ++k) {
                    const double apk = a[p][k], aqk = a[q][k];
                    a[p][k] = c * apk - s * aqk;
                    a[q][k] = s * apk + c * aqk;
                }
                for (int k = 0; k < 3; ++k) {
                    const double ekp = e[k][p], ekq = e[k][q];
                    e[k][p] = c * ekp - s * ekq;
                    e[k][q] = s * ekp + c * ekq;
                }
            }
    std::array<int, 3> order{0, 1, 2};
    std::sort(order.begin(), order.end(), [&](int x, int y) { return a[x][x] > a[y][y]; });
    mean = glm::vec3(m);
    std::array<glm::vec3, 3> axes;
    for (int i = 0; i < 3; ++i) axes[static_cast<size_t>(i)] = glm::normalize(glm::vec3(e[0][order[i]], e[1][order[i]], e[2][order[i]]));
    if (glm::dot(glm::cross(axes[0], axes[1]), axes[2]) < 0) axes[2] = -axes[2];  // right-handed
    return axes;
}

// A principal curve: points spaced along the main axis, moved to the centroids of the voxels
// nearest to them, smoothed and re-spaced, a few times. It follows a curved tube.
std::vector<glm::vec3> principalCurve(const std::vector<glm::vec3>& points, const glm::vec3& mean, const glm::vec3& axis,
                                      int count)
{
    float lo = 1e30f, hi = -1e30f;
    for (const auto& p : points) {
        const float s = glm::dot(p - mean, axis);
        lo = std::min(lo, s);
        hi = std::max(hi, s);
    }
    std::vector<glm::vec3> c(static_cast<size_t>(count));
    for (int b = 0; b < count; ++b) c[static_cast<size_t>(b)] = mean + axis * (lo + (b + 0.5f) * (hi - lo) / count);
    for (int iteration = 0; iteration < 8; ++iteration) {
        std::vector<glm::dvec3> sum(c.size(), glm::dvec3(0.0));
        std::vector<int> n(c.size(), 0);
        for (const auto& p : points) {
            size_t best = 0;
            float bestD = 1e30f;
            for (size_t b = 0; b < c.size(); ++b) {
                const glm::vec3 d = p - c[b];
                const float dd = glm::dot(d, d);
                if (dd < bestD) bestD = dd, best = b;
            }
            sum[best] += glm::dvec3(p);
            ++n[best];
        }
        for (size_t b = 0; b < c.size(); ++b)
            if (n[b] > 0) c[b] = glm::vec3(sum[b] / static_cast<double>(n[b]));
        std::vector<glm::vec3> smooth = c;
        for (size_t b = 1; b + 1 < c.size(); ++b) smooth[b] = 0.25f * c[b - 1] + 0.5f * c[b] + 0.25f * c[b + 1];
        c = smooth;
    }
    return c;
}

// A polyline measured by arc length.
struct Curve {
    std::vector<glm::vec3> points;
    std::vector<float> length;  // cumulative

    explicit Curve(std::vector<glm::vec3> p) : points(std::move(p))
    {
        length.push_back(0);
        for (size_t i = 1; i < points.size(); ++i) length.push_back(length.back() + glm::length(points[i] - points[i - 1]));
    }
    float total() const { return length.back(); }
    glm::vec3 at(float s) const
    {
        s = std::clamp(s, 0.0f, total());
        size_t i = 1;
        while (i + 1 < points.size() && length[i] < s) ++i;
        const float span = length[i] - length[i - 1];
        return glm::mix(points[i - 1], points[i], span > 0 ? (s - length[i - 1]) / span : 0.0f);
    }
    glm::vec3 tangent(float s) const
    {
        const float h = 0.02f * total();
        return glm::normalize(at(s + h) - at(s - h));
    }
};

// The centre line from one end of the object to the other: the principal curve, extended
// from its end points along its direction to the boundary.
Curve centreLine(const LabelField& field, const std::vector<glm::vec3>& voxels, int rows)
{
    glm::vec3 mean;
    const auto axes = principalAxes(voxels, mean);
    std::vector<glm::vec3> c = principalCurve(voxels, mean, axes[0], std::max(8, 3 * rows));
    const glm::vec3 startDir = glm::normalize(c.front() - c[1]);
    const glm::vec3 endDir = glm::normalize(c.back() - c[c.size() - 2]);
    c.insert(c.begin(), c.front() + field.toBoundary(c.front(), startDir) * startDir);
    c.push_back(c.back() + field.toBoundary(c.back(), endDir) * endDir);
    return Curve(std::move(c));
}

// Rows denser toward the ends, where the caps curve fastest: half linear, half cosine.
float rowPosition(int i, int rows)
{
    const float x = static_cast<float>(i) / static_cast<float>(rows - 1);
    return 0.5f * x + 0.25f * (1.0f - std::cos(kPi * x));
}

Spoke spoke(const LabelField& field, const glm::vec3& tail, const glm::vec3& dir)
{
    return {tail, tail + field.toBoundary(tail, dir) * dir};
}

std::vector<Spoke> tubeRing(const LabelField& field, const glm::vec3& c, const glm::vec3& n, const glm::vec3& b, int spokes)
{
    std::vector<Spoke> ring;
    for (int k = 0; k < spokes; ++k) {
        const float angle = 2.0f * kPi * static_cast<float>(k) / static_cast<float>(spokes);
        ring.push_back(spoke(field, c, std::cos(angle) * n + std::sin(angle) * b));
    }
    return ring;
}

// A slab's cross-section: atoms across the sheet with top and bottom spokes, and at each
// edge a fan of three crest spokes. Ring order, v ascending: crest of atom 0 (the seam, v = 0),
// over the top to atom m-1, its crest (v = 0.5), back along the bottom.
std::vector<Spoke> slabRing(const LabelField& field, const glm::vec3& c, const glm::vec3& n, const glm::vec3& b, int columns)
{
    const float plus = field.toBoundary(c, n), minus = field.toBoundary(c, -n);
    const float width = plus + minus, inset = 0.12f * width;
    std::vector<glm::vec3> medial, top, bottom;
    for (int j = 0; j < columns; ++j) {
        const float a = -minus + inset + (width - 2 * inset) * static_cast<float>(j) / static_cast<float>(columns - 1);
        const glm::vec3 p = c + a * n;
        const float up = field.toBoundary(p, b), down = field.toBoundary(p, -b);
        medial.push_back(p + 0.5f * (up - down) * b);
        top.push_back(p + up * b);
        bottom.push_back(p - down * b);
    }
    auto fan = [&](const glm::vec3& tail, float side, float degrees) {
        const float phi = degrees * kPi / 180.0f;
        return spoke(field, tail, std::cos(phi) * b + side * std::sin(phi) * n);
    };
    const glm::vec3 first = medial.front(), last = medial.back();
    std::vector<Spoke> ring{fan(first, -1, 90), fan(first, -1, 45)};
    for (int j = 0; j < columns; ++j) ring.push_back({medial[static_cast<size_t>(j)], top[static_cast<size_t>(j)]});
    ring.push_back(fan(last, 1, 45));
    ring.push_back(fan(last, 1, 90));
    ring.push_back(fan(last, 1, 135));
    for (int j = columns - 1; j >= 0; --j) ring.push_back({medial[static_cast<size_t>(j)], bottom[static_cast<size_t>(j)]});
    ring.push_back(fan(first, -1, 135));
    return ring;
}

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

std::vector<glm::vec3> labelSurface(const LabelField& field)
{
    const Volume& v = field.volume();
    const auto& s = v.geometry.size;
    auto inside = [&](int i, int j, int k) {
        if (i < 0 || j < 0 || k < 0 || i >= s.x || j >= s.y || k >= s.z) return false;
        return static_cast<int>(v.at(v.index(i, j, k))) == field.value();
    };
    std::vector<glm::vec3> out;
    const glm::ivec3 steps[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (int k = 0; k < s.z; ++k)
        for (int j = 0; j < s.y; ++j)
            for (int i = 0; i < s.x; ++i) {
                if (!inside(i, j, k)) continue;
                for (const auto& d : steps)
                    if (!inside(i + d.x, j + d.y, k + d.z))
                        out.push_back(glm::vec3(v.geometry.indexToWorld(glm::dvec3(i, j, k) + 0.5 * glm::dvec3(d))));
            }
    return out;
}

}  // namespace

FitReport measureFit(const MedialModel& model, const LabelField& field, int density)
{
    const Mesh boundary = model.surface(1.0f, density);
    const TriangleGrid grid(boundary, 2.0f * field.voxel());
    // At most 50 000 surface samples, evenly taken: a head has 400 000 and the figures settle
    // long before that.
    const std::vector<glm::vec3> surface = labelSurface(field);
    const size_t stride = std::max<size_t>(1, surface.size() / 50000);
    std::vector<float> d;
    for (size_t i = 0; i < surface.size(); i += stride) d.push_back(grid.distance(surface[i]) / field.voxel());
    FitReport r;
    r.samples = d.size();
    if (d.empty()) return r;
    std::sort(d.begin(), d.end());
    r.mean = std::accumulate(d.begin(), d.end(), 0.0) / static_cast<double>(d.size());
    r.p95 = d[std::min(d.size() - 1, static_cast<size_t>(0.95 * static_cast<double>(d.size())))];
    r.max = d.back();
    return r;
}

MedialModel fitMedial(const LabelField& field, const FitRequest& request)
{
    const std::vector<glm::vec3> voxels = insideVoxels(field);
    if (voxels.size() < 27) throw IoError("label " + std::to_string(field.value()) + " has " + std::to_string(voxels.size()) +
                                          " voxels: too few to fit a medial model");
    glm::vec3 mean;
    const auto axes = principalAxes(voxels, mean);
    const Curve curve = centreLine(field, voxels, request.rows);
    MedialModel model;
    model.kind = request.kind;
    model.grid = {request.rows, request.kind == MedialKind::Slab ? request.columns : 1};
    const int around = request.kind == MedialKind::Slab ? 2 * request.columns + 6 : request.spokes;
    glm::vec3 n = glm::normalize(axes[1] - glm::dot(axes[1], curve.tangent(0)) * curve.tangent(0));
    for (int i = 0; i < request.rows; ++i) {
        const float s = rowPosition(i, request.rows) * curve.total();
        const glm::vec3 c = curve.at(s), t = curve.tangent(s);
        // Tubes carry their frame along the curve (parallel transport); slabs keep the sheet's
        // across direction, the second principal axis.
        const glm::vec3 reference = request.kind == MedialKind::Tube ? n : axes[1];
        n = glm::normalize(reference - glm::dot(reference, t) * t);
        const glm::vec3 b = glm::cross(t, n);
        MedialRow row;
        row.u = s / curve.total();
        if (i == 0 || i == request.rows - 1) row.spokes.assign(static_cast<size_t>(around), Spoke{c, c});
        else if (request.kind == MedialKind::Tube) row.spokes = tubeRing(field, c, n, b, request.spokes);
        else row.spokes = slabRing(field, c, n, b, request.columns);
        model.rows.push_back(std::move(row));
    }
    return model;
}

}  // namespace mgr
