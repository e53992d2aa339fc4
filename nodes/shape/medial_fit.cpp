#include "nodes/shape/medial_fit.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <future>
#include <map>
#include <numeric>
#include <optional>
#include <limits>
#include <queue>
#include <unordered_map>

#include "nodes/shape/fit_quality.h"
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
    toIndex_ = glm::dmat3(1.0 / g.spacing.x, 0, 0, 0, 1.0 / g.spacing.y, 0, 0, 0, 1.0 / g.spacing.z) * glm::inverse(g.direction);
    const size_t stride = static_cast<size_t>(std::max(1, labels.components));  // the first component
    visitScalar(labels.scalar, [&](auto type) {
        using T = typename decltype(type)::type;
        const T* v = labels.as<T>();
        auto has = [&](int i, int j, int k) { return std::trunc(static_cast<double>(v[labels.index(i, j, k) * stride])) == value; };
        glm::ivec3 lo(g.size), hi(-1);
        for (int k = 0; k < g.size.z; ++k)
            for (int j = 0; j < g.size.y; ++j)
                for (int i = 0; i < g.size.x; ++i)
                    if (has(i, j, k)) lo = glm::min(lo, glm::ivec3(i, j, k)), hi = glm::max(hi, glm::ivec3(i, j, k));
        if (hi.x < 0) return;
        low_ = glm::max(lo - 1, glm::ivec3(0));
        size_ = glm::min(hi + 2, g.size) - low_;
        mask_.assign(static_cast<size_t>(size_.x) * static_cast<size_t>(size_.y) * static_cast<size_t>(size_.z), 0);
        for (int k = 0; k < size_.z; ++k)
            for (int j = 0; j < size_.y; ++j)
                for (int i = 0; i < size_.x; ++i)
                    mask_[(static_cast<size_t>(k) * size_.y + j) * size_.x + i] = has(low_.x + i, low_.y + j, low_.z + k);
    });
}

float LabelField::at(const glm::vec3& world) const
{
    const glm::dvec3 p = toIndex_ * (glm::dvec3(world) - labels_.geometry.origin) - glm::dvec3(low_);
    const glm::ivec3 lo = glm::ivec3(glm::floor(p));
    if (glm::any(glm::lessThan(lo, glm::ivec3(-1))) || glm::any(glm::greaterThanEqual(lo, size_))) return 0.0f;
    const glm::dvec3 f = p - glm::dvec3(lo);
    double sum = 0;
    for (int c = 0; c < 8; ++c) {
        const glm::ivec3 q = lo + glm::ivec3(c & 1, (c >> 1) & 1, (c >> 2) & 1);
        if (glm::any(glm::lessThan(q, glm::ivec3(0))) || glm::any(glm::greaterThanEqual(q, size_))) continue;
        if (!mask_[(static_cast<size_t>(q.z) * size_.y + q.y) * size_.x + q.x]) continue;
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

// The label's largest 26-connected piece on a crop of its grid: what the fit follows. (A
// label in two pieces, a bilateral atlas label, fits one of them: split it first, image.segment.)
struct ObjectGrid {
    Geometry grid;               // the crop, on the label's own grid
    std::vector<std::uint8_t> in;  // per crop voxel: 1 in the piece
    std::vector<int> voxels;       // crop indices of the piece's voxels
    std::vector<std::array<int, 6>> faces;  // per piece voxel: its face neighbours' positions in `voxels`, -1 outside

    int at(const glm::ivec3& p) const { return (p.z * grid.size.y + p.y) * grid.size.x + p.x; }
    glm::ivec3 cell(int index) const
    {
        return {index % grid.size.x, (index / grid.size.x) % grid.size.y, index / (grid.size.x * grid.size.y)};
    }
    bool inside(const glm::ivec3& p) const
    {
        return glm::all(glm::greaterThanEqual(p, glm::ivec3(0))) && glm::all(glm::lessThan(p, grid.size)) && in[static_cast<size_t>(at(p))];
    }
    glm::vec3 world(int v) const { return glm::vec3(grid.indexToWorld(glm::dvec3(cell(voxels[static_cast<size_t>(v)])))); }
};

const std::vector<glm::ivec3>& neighbours26()
{
    static const std::vector<glm::ivec3> n = [] {
        std::vector<glm::ivec3> out;
        for (int z = -1; z <= 1; ++z)
            for (int y = -1; y <= 1; ++y)
                for (int x = -1; x <= 1; ++x)
                    if (x || y || z) out.push_back({x, y, z});
        return out;
    }();
    return n;
}

ObjectGrid objectGrid(const LabelField& field)
{
    const Volume& v = field.volume();
    const Geometry& g = v.geometry;
    glm::ivec3 lo(g.size), hi(-1);
    for (int k = 0; k < g.size.z; ++k)
        for (int j = 0; j < g.size.y; ++j)
            for (int i = 0; i < g.size.x; ++i)
                if (static_cast<int>(v.at(v.index(i, j, k))) == field.value()) lo = glm::min(lo, {i, j, k}), hi = glm::max(hi, {i, j, k});
    ObjectGrid o;
    if (hi.x < 0) return o;
    o.grid = g;
    o.grid.size = hi - lo + 1;
    o.grid.origin = g.indexToWorld(glm::dvec3(lo));
    std::vector<std::uint8_t> label(o.grid.voxelCount(), 0);
    for (int k = 0; k < o.grid.size.z; ++k)
        for (int j = 0; j < o.grid.size.y; ++j)
            for (int i = 0; i < o.grid.size.x; ++i)
                label[static_cast<size_t>(o.at({i, j, k}))] =
                    static_cast<int>(v.at(v.index(lo.x + i, lo.y + j, lo.z + k))) == field.value();
    // The largest piece, by flood fill.
    std::vector<int> piece(label.size(), -1), sizes;
    for (size_t start = 0; start < label.size(); ++start) {
        if (!label[start] || piece[start] >= 0) continue;
        const int id = static_cast<int>(sizes.size());
        sizes.push_back(0);
        std::vector<int> stack{static_cast<int>(start)};
        piece[start] = id;
        while (!stack.empty()) {
            const glm::ivec3 p = o.cell(stack.back());
            stack.pop_back();
            ++sizes.back();
            for (const auto& d : neighbours26()) {
                const glm::ivec3 q = p + d;
                if (glm::any(glm::lessThan(q, glm::ivec3(0))) || glm::any(glm::greaterThanEqual(q, o.grid.size))) continue;
                const size_t qi = static_cast<size_t>(o.at(q));
                if (label[qi] && piece[qi] < 0) piece[qi] = id, stack.push_back(static_cast<int>(qi));
            }
        }
    }
    const int largest = static_cast<int>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
    o.in.assign(label.size(), 0);
    std::vector<int> position(label.size(), -1);
    for (size_t i = 0; i < label.size(); ++i)
        if (piece[i] == largest) o.in[i] = 1, position[i] = static_cast<int>(o.voxels.size()), o.voxels.push_back(static_cast<int>(i));
    static const glm::ivec3 kFaces[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (int vi : o.voxels) {
        std::array<int, 6> f;
        for (int a = 0; a < 6; ++a) {
            const glm::ivec3 q = o.cell(vi) + kFaces[a];
            f[static_cast<size_t>(a)] = o.inside(q) ? position[static_cast<size_t>(o.at(q))] : -1;
        }
        o.faces.push_back(f);
    }
    return o;
}

// The moves of the geodesic metric: every step in the 5 x 5 x 5 neighbourhood that is not a
// multiple of a shorter one. With the 26-neighbourhood alone distances are up to 8 % long in
// some directions, and the farthest pair of a round object lands off its axis; with these, 2 %.
const std::vector<glm::ivec3>& moves()
{
    static const std::vector<glm::ivec3> m = [] {
        std::vector<glm::ivec3> out;
        for (int z = -2; z <= 2; ++z)
            for (int y = -2; y <= 2; ++y)
                for (int x = -2; x <= 2; ++x) {
                    const int g = std::gcd(std::gcd(std::abs(x), std::abs(y)), std::abs(z));
                    if (g == 1) out.push_back({x, y, z});
                }
        return out;
    }();
    return m;
}

// Geodesic distances (mm) inside the piece from `sources` (positions in `voxels`), Dijkstra over
// moves(); a long move needs the voxels it passes between inside too.
std::vector<float> geodesic(const ObjectGrid& o, const std::vector<int>& sources)
{
    std::vector<int> position(o.in.size(), -1);
    for (size_t i = 0; i < o.voxels.size(); ++i) position[static_cast<size_t>(o.voxels[i])] = static_cast<int>(i);
    std::vector<float> step;
    for (const auto& d : moves()) step.push_back(static_cast<float>(glm::length(glm::dvec3(d) * o.grid.spacing)));
    std::vector<float> dist(o.voxels.size(), std::numeric_limits<float>::infinity());
    using Item = std::pair<float, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    for (int s : sources) dist[static_cast<size_t>(s)] = 0, queue.push({0.0f, s});
    while (!queue.empty()) {
        const auto [d, v] = queue.top();
        queue.pop();
        if (d > dist[static_cast<size_t>(v)]) continue;
        const glm::ivec3 p = o.cell(o.voxels[static_cast<size_t>(v)]);
        for (size_t n = 0; n < moves().size(); ++n) {
            const glm::ivec3 m = moves()[n], q = p + m;
            if (!o.inside(q)) continue;
            const bool far = glm::any(glm::greaterThan(glm::abs(m), glm::ivec3(1)));
            if (far && (!o.inside(p + m / 2) || !o.inside(p + (m - m / 2)))) continue;
            const int w = position[static_cast<size_t>(o.at(q))];
            const float nd = d + step[n];
            if (nd < dist[static_cast<size_t>(w)]) dist[static_cast<size_t>(w)] = nd, queue.push({nd, w});
        }
    }
    return dist;
}

int farthest(const std::vector<float>& dist)
{
    int best = 0;
    for (size_t i = 0; i < dist.size(); ++i)
        if (dist[i] > dist[static_cast<size_t>(best)]) best = static_cast<int>(i);
    return best;
}

// u along the object: harmonic (Laplace's equation, zero flux through the label's surface)
// between the voxels near one end (u = 0) and near the other (u = 1), by over-relaxed
// Gauss-Seidel from the ratio of geodesic distances. Its level sets are the object's cross
// sections: they never cross, whatever the object's pose or bend (Laplace-based coordinates
// as in UVC and Cobiveco).
std::vector<float> alongObject(const ObjectGrid& o, const std::vector<float>& fromA, const std::vector<float>& fromB, float cap)
{
    const size_t n = o.voxels.size();
    std::vector<float> u(n);
    std::vector<std::uint8_t> fixed(n, 0);
    for (size_t i = 0; i < n; ++i) {
        u[i] = fromA[i] / std::max(1e-6f, fromA[i] + fromB[i]);
        if (fromA[i] <= cap) u[i] = 0, fixed[i] = 1;
        if (fromB[i] <= cap) u[i] = 1, fixed[i] = 1;
    }
    const glm::dvec3 h = o.grid.spacing;
    const float weight[6] = {static_cast<float>(1 / (h.x * h.x)), static_cast<float>(1 / (h.x * h.x)),
                             static_cast<float>(1 / (h.y * h.y)), static_cast<float>(1 / (h.y * h.y)),
                             static_cast<float>(1 / (h.z * h.z)), static_cast<float>(1 / (h.z * h.z))};
    // The voxels not held, each with its neighbours inside and their weights (zero flux through
    // the surface: an outside neighbour does not count).
    struct Free {
        size_t at;
        int count = 0;
        float total = 0;
        std::array<int, 6> next{};
        std::array<float, 6> weight{};
    };
    std::vector<Free> free;
    for (size_t i = 0; i < n; ++i) {
        if (fixed[i]) continue;
        Free f{i};
        for (int a = 0; a < 6; ++a) {
            const int w = o.faces[i][static_cast<size_t>(a)];
            if (w < 0) continue;
            f.next[static_cast<size_t>(f.count)] = w, f.weight[static_cast<size_t>(f.count++)] = weight[a];
            f.total += weight[a];
        }
        if (f.total != 0) free.push_back(f);
    }
    constexpr float kOmega = 1.85f;
    for (int iteration = 0; iteration < 600; ++iteration) {
        float change = 0;
        for (const Free& f : free) {
            float sum = 0;
            for (int k = 0; k < f.count; ++k) sum += f.weight[static_cast<size_t>(k)] * u[static_cast<size_t>(f.next[static_cast<size_t>(k)])];
            const float next = u[f.at] + kOmega * (sum / f.total - u[f.at]);
            change = std::max(change, std::abs(next - u[f.at]));
            u[f.at] = next;
        }
        if (change < 1e-5f) break;
    }
    return u;
}

// The object's axis: the centroids of thin slices of u (its level sets, the cross-sections)
// and each slice's mean u gradient, the normal of the section's plane. Smoothed, and extended
// from its ends to the boundary toward the end voxels. Its smoothness comes from u, not from the
// model's grid; and a section near an end, where the level sets are caps round a corner, is
// cut square to the cap rather than along the centroids' path, which turns there.
struct Axis {
    Curve curve;
    std::vector<glm::vec3> normal;  // per curve point: the section plane's normal, along increasing u
    std::vector<float> level;       // per curve point: its slice's mean u

    // The segment and fraction of arc length s.
    std::pair<size_t, float> segment(float s) const
    {
        size_t i = 1;
        while (i + 1 < curve.points.size() && curve.length[i] < s) ++i;
        const float span = curve.length[i] - curve.length[i - 1];
        return {i, span > 0 ? std::clamp((s - curve.length[i - 1]) / span, 0.0f, 1.0f) : 0.0f};
    }
    glm::vec3 normalAt(float s) const
    {
        const auto [i, f] = segment(s);
        return glm::normalize(glm::mix(normal[i - 1], normal[i], f));
    }
    float levelAt(float s) const
    {
        const auto [i, f] = segment(s);
        return glm::mix(level[i - 1], level[i], f);
    }
};

// u anywhere in the piece: trilinear over the voxel centres that are in it; NaN elsewhere.
class Harmonic {
public:
    Harmonic(const ObjectGrid& o, const std::vector<float>& u) : o_(o), grid_(o.in.size(), std::nanf(""))
    {
        for (size_t i = 0; i < o.voxels.size(); ++i) grid_[static_cast<size_t>(o.voxels[i])] = u[i];
    }
    float at(const glm::vec3& world) const
    {
        const glm::dvec3 p = o_.grid.worldToIndex(glm::dvec3(world));
        const glm::ivec3 lo = glm::ivec3(glm::floor(p));
        const glm::dvec3 f = p - glm::dvec3(lo);
        double sum = 0, weight = 0;
        for (int c = 0; c < 8; ++c) {
            const glm::ivec3 q = lo + glm::ivec3(c & 1, (c >> 1) & 1, (c >> 2) & 1);
            if (!o_.inside(q)) continue;
            const double w = (c & 1 ? f.x : 1 - f.x) * (c & 2 ? f.y : 1 - f.y) * (c & 4 ? f.z : 1 - f.z);
            sum += w * grid_[static_cast<size_t>(o_.at(q))];
            weight += w;
        }
        return weight > 1e-9 ? static_cast<float>(sum / weight) : std::nanf("");
    }

private:
    const ObjectGrid& o_;
    std::vector<float> grid_;
};

// The gradient of u at each voxel (world, per mm): central differences where both face
// neighbours are inside, one-sided where one is.
std::vector<glm::vec3> gradientOf(const ObjectGrid& o, const std::vector<float>& u)
{
    std::vector<glm::vec3> g(u.size(), glm::vec3(0.0f));
    for (size_t i = 0; i < u.size(); ++i) {
        glm::dvec3 index(0.0);
        for (int a = 0; a < 3; ++a) {
            const int up = o.faces[i][static_cast<size_t>(2 * a)], down = o.faces[i][static_cast<size_t>(2 * a + 1)];
            const double hi = up >= 0 ? u[static_cast<size_t>(up)] : u[i], lo = down >= 0 ? u[static_cast<size_t>(down)] : u[i];
            const int steps = (up >= 0) + (down >= 0);
            index[a] = steps ? (hi - lo) / (steps * o.grid.spacing[a]) : 0.0;
        }
        g[i] = glm::vec3(o.grid.direction * index);  // index axes to world (spacing already divided)
    }
    return g;
}

Axis objectAxis(const LabelField& field, const ObjectGrid& o, const std::vector<float>& u, float length,
                const glm::vec3& endA, const glm::vec3& endB, float smoothing, MedialKind kind)
{
    const int bins = std::clamp(static_cast<int>(length / field.voxel()), 12, 160);
    const std::vector<glm::vec3> grad = gradientOf(o, u);
    std::vector<glm::dvec3> sum(static_cast<size_t>(bins), glm::dvec3(0.0)), normal(static_cast<size_t>(bins), glm::dvec3(0.0));
    std::vector<double> levels(static_cast<size_t>(bins), 0.0);
    std::vector<int> count(static_cast<size_t>(bins), 0);
    for (size_t i = 0; i < o.voxels.size(); ++i) {
        const size_t b = static_cast<size_t>(std::min(bins - 1, static_cast<int>(u[i] * static_cast<float>(bins))));
        sum[b] += glm::dvec3(o.world(static_cast<int>(i)));
        levels[b] += u[i];
        const float l = glm::length(grad[i]);
        if (l > 0) normal[b] += glm::dvec3(grad[i] / l);
        ++count[b];
    }
    std::vector<glm::vec3> c, nrm;
    std::vector<float> lvl;
    for (size_t b = 0; b < static_cast<size_t>(bins); ++b)
        if (count[b] > 0 && glm::length(normal[b]) > 0) {
            c.push_back(glm::vec3(sum[b] / static_cast<double>(count[b])));
            nrm.push_back(glm::vec3(glm::normalize(normal[b])));
            lvl.push_back(static_cast<float>(levels[b] / count[b]));
        }
    if (c.size() < 3) throw IoError("label " + std::to_string(field.value()) + " is too small to fit a medial model");
    // Passes of a [1 2 1] / 4 filter, each adding half a slice to the variance: sigma = smoothing mm.
    const float slice = std::max(length, field.voxel()) / static_cast<float>(c.size());
    const int passes = std::max(3, static_cast<int>(std::lround(2.0f * std::pow(smoothing / slice, 2.0f))));
    for (int pass = 0; pass < passes; ++pass) {
        auto sc = c;
        auto sn = nrm;
        for (size_t b = 1; b + 1 < c.size(); ++b) {
            sc[b] = 0.25f * c[b - 1] + 0.5f * c[b] + 0.25f * c[b + 1];
            sn[b] = glm::normalize(nrm[b - 1] + 2.0f * nrm[b] + nrm[b + 1]);
        }
        c = sc, nrm = sn;
    }
    // To the boundary, toward the end voxels the geodesic sweep found (the first slices'
    // centroids lie a voxel apart, too close to give a direction).
    auto toEnd = [&](const glm::vec3& from, const glm::vec3& end, const glm::vec3& inner) {
        const glm::vec3 d = end - from;
        return glm::length(d) > 0.5f * field.voxel() ? glm::normalize(d) : glm::normalize(from - inner);
    };
    // A tube's ends lie halfway between that direction and square to its last sections: toward
    // the end voxel alone, the last ring's plane stood oblique to the cap and one side of the
    // cap folded (Heschl's gyrus). A slab's sections need its ends where the voxels are.
    glm::vec3 startDir = toEnd(c.front(), endA, c[std::min<size_t>(3, c.size() - 1)]);
    glm::vec3 endDir = toEnd(c.back(), endB, c[c.size() - 1 - std::min<size_t>(3, c.size() - 1)]);
    if (kind == MedialKind::Tube) {
        startDir = glm::normalize(glm::mix(startDir, -nrm.front(), 0.5f));
        endDir = glm::normalize(glm::mix(endDir, nrm.back(), 0.5f));
    }
    c.insert(c.begin(), c.front() + field.toBoundary(c.front(), startDir) * startDir);
    c.push_back(c.back() + field.toBoundary(c.back(), endDir) * endDir);
    nrm.insert(nrm.begin(), nrm.front());
    nrm.push_back(nrm.back());
    lvl.insert(lvl.begin(), 0.0f);
    lvl.push_back(1.0f);
    return Axis{Curve(std::move(c)), std::move(nrm), std::move(lvl)};
}

// The ends of the object: the two voxels farthest apart along the inside (a double sweep of
// geodesic distance), with the distances from each.
struct Ends {
    std::vector<float> fromA, fromB;
    float length = 0;
    glm::vec3 a{0.0f}, b{0.0f};  // world mm of the two end voxels
};

// The voxel of `region` (a predicate on voxel positions) nearest the region's centroid.
template <class Region> int centreOf(const ObjectGrid& o, Region region)
{
    glm::dvec3 mean(0.0);
    int count = 0;
    for (size_t i = 0; i < o.voxels.size(); ++i)
        if (region(i)) mean += glm::dvec3(o.world(static_cast<int>(i))), ++count;
    mean /= std::max(1, count);
    int best = -1;
    double nearest = 1e300;
    for (size_t i = 0; i < o.voxels.size(); ++i) {
        if (!region(i)) continue;
        const double d = glm::length(glm::dvec3(o.world(static_cast<int>(i))) - mean);
        if (d < nearest) nearest = d, best = static_cast<int>(i);
    }
    return best;
}

Ends objectEnds(const ObjectGrid& o)
{
    const int centre = centreOf(o, [](size_t) { return true; });
    const int a = farthest(geodesic(o, {centre}));
    Ends e;
    e.fromA = geodesic(o, {a});
    const int b = farthest(e.fromA);
    e.fromB = geodesic(o, {b});
    e.length = e.fromA[static_cast<size_t>(b)];
    e.a = o.world(a);
    e.b = o.world(b);
    return e;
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

// A slab's row section may follow u's level set instead of its plane: the level set near the
// row as a height z(x, y) along the plane's normal t over the plane's (n, b) coordinates, a
// quadric fitted to the voxels within a voxel of the level. Planes of neighbouring rows tilt
// against each other and meet inside a sheet that bends, and the band between rows then cuts
// one section short here and the next there, the more the finer the rows (AAL's right
// thalamus turned 196 degrees at 17 rows, 2 281 at 34); level sets never meet. Beyond the
// voxels it was fitted to, the height stays what it is at their edge.
struct Lift {
    glm::vec3 c{0.0f}, n{1, 0, 0}, b{0, 1, 0}, t{0, 0, 1};
    std::array<float, 6> a{};  // 1, x, y, x^2, xy, y^2
    glm::vec2 lo{0.0f}, hi{0.0f};

    float z(glm::vec2 p) const
    {
        p = glm::clamp(p, lo, hi);
        return a[0] + a[1] * p.x + a[2] * p.y + a[3] * p.x * p.x + a[4] * p.x * p.y + a[5] * p.y * p.y;
    }
    glm::vec3 world(const glm::vec2& p) const { return c + p.x * n + p.y * b + z(p) * t; }
    // The direction d (in the plane's coordinates) at p, along the level set.
    glm::vec3 direction(glm::vec2 p, const glm::vec2& d) const
    {
        const bool inside = p.x > lo.x && p.x < hi.x && p.y > lo.y && p.y < hi.y;
        p = glm::clamp(p, lo, hi);
        const glm::vec2 slope = inside ? glm::vec2(a[1] + 2 * a[3] * p.x + a[4] * p.y, a[2] + a[4] * p.x + 2 * a[5] * p.y) : glm::vec2(0.0f);
        return glm::normalize(d.x * n + d.y * b + glm::dot(slope, d) * t);
    }
};

// Least squares of the quadric to the voxels whose u is within `tolerance` of `level`, its
// curvature terms held toward 0 by a ridge of one voxel's worth; the plane (z = 0) with too
// few voxels.
Lift levelSurface(const ObjectGrid& o, const std::vector<float>& u, float level, float tolerance, const glm::vec3& c,
                  const glm::vec3& n, const glm::vec3& b, const glm::vec3& t, float voxel)
{
    Lift lift{c, n, b, t};
    double m[6][7] = {};
    glm::vec2 lo(1e30f), hi(-1e30f);
    int count = 0;
    for (size_t i = 0; i < u.size(); ++i) {
        if (std::abs(u[i] - level) > tolerance) continue;
        const glm::vec3 q = o.world(static_cast<int>(i)) - c;
        const double x = glm::dot(q, n), y = glm::dot(q, b), z = glm::dot(q, t);
        const double f[6] = {1, x, y, x * x, x * y, y * y};
        for (int r = 0; r < 6; ++r) {
            for (int k = 0; k < 6; ++k) m[r][k] += f[r] * f[k];
            m[r][6] += f[r] * z;
        }
        lo = glm::min(lo, glm::vec2(x, y)), hi = glm::max(hi, glm::vec2(x, y));
        ++count;
    }
    if (count < 12) return lift;
    const double ridge = 10.0 * static_cast<double>(count) * std::pow(static_cast<double>(voxel), 4.0);
    for (int r = 3; r < 6; ++r) m[r][r] += ridge;
    m[0][0] += 1e-6 * count, m[1][1] += 1e-6 * count * voxel * voxel, m[2][2] += 1e-6 * count * voxel * voxel;
    for (int col = 0; col < 6; ++col) {  // Gauss-Jordan with partial pivoting
        int pivot = col;
        for (int r = col + 1; r < 6; ++r)
            if (std::abs(m[r][col]) > std::abs(m[pivot][col])) pivot = r;
        if (std::abs(m[pivot][col]) < 1e-12) return lift;
        std::swap(m[col], m[pivot]);
        for (int r = 0; r < 6; ++r) {
            if (r == col) continue;
            const double f = m[r][col] / m[col][col];
            for (int k = col; k < 7; ++k) m[r][k] -= f * m[col][k];
        }
    }
    for (int r = 0; r < 6; ++r) lift.a[static_cast<size_t>(r)] = static_cast<float>(m[r][6] / m[r][r]);
    lift.lo = lo, lift.hi = hi;
    return lift;
}

// A slab's cross-section through c, on the plane of n (across the sheet) and b (through it) or
// lifted from it: the section of the label sampled on a fine 2D grid, its two ends farthest
// apart within it, and the centroids of thin slices between them: the sheet's own midline,
// which may bend (a corpus callosum, a gyrus) where a straight chord would leave the object.
struct Section {
    std::vector<glm::vec2> midline;  // (along n, along b) from the end at -n to the end at +n
    std::vector<glm::vec2> through;  // per midline point: through the sheet, along w's level line
    glm::vec2 across{1.0f, 0.0f};    // the section's principal axis, with a positive n part
};

// Where a row's section may reach: the slice of u between the rows around it, so that no two
// rows' sections meet.
struct Band {
    const Harmonic* u = nullptr;
    float lo = 0, hi = 1;
    bool contains(const glm::vec3& p) const
    {
        const float v = u->at(p);
        return v >= lo && v <= hi;  // false for NaN: outside the piece
    }
};

Section sectionOf(const LabelField& field, const Lift& lift, float reach, const Band& band)
{
    const float h = 0.5f * field.voxel();
    const int half = std::max(4, static_cast<int>(std::ceil(reach / h)));
    const int side = 2 * half + 1;
    auto coord = [&](int i) { return static_cast<float>(i - half) * h; };
    // Whether a sample is in the label and the band, found when first asked: only the piece
    // of the section nearest c is used, and the square may be far larger (reach is the object's).
    std::vector<std::int8_t> in(static_cast<size_t>(side * side), -1);
    auto inside = [&](int i) {
        std::int8_t& known = in[static_cast<size_t>(i)];
        if (known < 0) {
            const glm::vec3 p = lift.world({coord(i % side), coord(i / side)});
            known = field.at(p) >= 0.5f && band.contains(p);
        }
        return known == 1;
    };
    // The piece of the section nearest c: its sample nearest c (the first in row order of those
    // as near), searched in square rings about c until a ring lies farther out than the best.
    int seed = -1;
    float best = 1e30f;
    for (int r = 0; r <= half && static_cast<float>(r) * h <= best; ++r)
        for (int y = half - r; y <= half + r; ++y)
            for (int x = half - r; x <= half + r; x += (y == half - r || y == half + r || r == 0) ? 1 : 2 * r) {
                const int i = y * side + x;
                if (!inside(i)) continue;
                const float d = std::hypot(coord(x), coord(y));
                if (d < best || (d == best && i < seed)) best = d, seed = i;
            }
    Section s;
    if (seed < 0) return s;
    auto distances = [&](int from) {
        std::vector<float> d(in.size(), -1.0f);
        using Item = std::pair<float, int>;
        std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
        d[static_cast<size_t>(from)] = 0;
        queue.push({0.0f, from});
        while (!queue.empty()) {
            const auto [dist, p] = queue.top();
            queue.pop();
            if (dist > d[static_cast<size_t>(p)]) continue;
            const int px = p % side, py = p / side;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int qx = px + dx, qy = py + dy;
                    if ((!dx && !dy) || qx < 0 || qy < 0 || qx >= side || qy >= side) continue;
                    const int q = qy * side + qx;
                    if (!inside(q)) continue;
                    const float nd = dist + h * ((dx && dy) ? 1.41421356f : 1.0f);
                    if (d[static_cast<size_t>(q)] < 0 || nd < d[static_cast<size_t>(q)]) d[static_cast<size_t>(q)] = nd, queue.push({nd, q});
                }
        }
        return d;
    };
    // The section's own across direction: its principal axis, signed along n, which the caller
    // carries from row to row (so a sheet that twists is followed, and v keeps its side).
    const std::vector<float> fromSeed = distances(seed);
    std::vector<int> piece;  // its samples, in row order
    for (int i = 0; i < side * side; ++i)
        if (fromSeed[static_cast<size_t>(i)] >= 0) piece.push_back(i);
    glm::dvec2 mean(0.0);
    int samples = 0;
    for (const int i : piece) mean += glm::dvec2(coord(i % side), coord(i / side)), ++samples;
    mean /= static_cast<double>(samples);
    double sxx = 0, sxy = 0, syy = 0;
    for (const int i : piece) {
        const glm::dvec2 d = glm::dvec2(coord(i % side), coord(i / side)) - mean;
        sxx += d.x * d.x, sxy += d.x * d.y, syy += d.y * d.y;
    }
    // The axis's angle from n, in (-90, 90] degrees, weighted by how elongated the section is: a
    // round one (near an end) has no axis to speak of and keeps n.
    double angle = 0.5 * std::atan2(2 * sxy, sxx - syy);
    const double spread = std::sqrt(0.25 * (sxx - syy) * (sxx - syy) + sxy * sxy);
    const double elongation = sxx + syy > 0 ? 2 * spread / (sxx + syy) : 0.0;  // (l1 - l2) / (l1 + l2)
    angle *= elongation;
    const glm::vec2 axis(static_cast<float>(std::cos(angle)), static_cast<float>(std::sin(angle)));
    s.across = axis;
    // Its ends: the extreme points along that axis.
    int p = seed, q = seed;
    auto along = [&](int i) { return glm::dot(glm::vec2(coord(i % side), coord(i / side)), axis); };
    for (const int i : piece) {
        if (along(i) < along(p)) p = i;
        if (along(i) > along(q)) q = i;
    }
    const std::vector<float> fromP = distances(p), fromQ = distances(q);
    const float width = fromP[static_cast<size_t>(q)];
    // w across the section: harmonic between its two ends, as u is along the object, so that
    // its level lines (the directions through the sheet) never cross.
    std::vector<float> w(in.size(), -1.0f);
    std::vector<std::uint8_t> fixed(in.size(), 0);
    for (const int i : piece) {
        w[static_cast<size_t>(i)] = fromP[static_cast<size_t>(i)] / std::max(1e-6f, fromP[static_cast<size_t>(i)] + fromQ[static_cast<size_t>(i)]);
        if (fromP[static_cast<size_t>(i)] <= 1.01f * h) w[static_cast<size_t>(i)] = 0, fixed[static_cast<size_t>(i)] = 1;
        if (fromQ[static_cast<size_t>(i)] <= 1.01f * h) w[static_cast<size_t>(i)] = 1, fixed[static_cast<size_t>(i)] = 1;
    }
    const int steps[4] = {1, -1, side, -side};
    auto neighbour = [&](int i, int k) {
        const int x = i % side, j = i + steps[k];
        if ((k == 0 && x == side - 1) || (k == 1 && x == 0) || j < 0 || j >= side * side) return -1;
        return w[static_cast<size_t>(j)] >= 0 ? j : -1;
    };
    // The section's samples that are not held at 0 or 1, each with its neighbours in the section.
    struct Free {
        int at;
        int count = 0;
        std::array<int, 4> next{};
    };
    std::vector<Free> free;
    for (const int i : piece) {
        if (fixed[static_cast<size_t>(i)]) continue;
        Free f{i};
        for (int k = 0; k < 4; ++k)
            if (const int j = neighbour(i, k); j >= 0) f.next[static_cast<size_t>(f.count++)] = j;
        if (f.count) free.push_back(f);
    }
    for (int iteration = 0; iteration < 400; ++iteration) {
        float change = 0;
        for (const Free& f : free) {
            float sum = 0;
            for (int k = 0; k < f.count; ++k) sum += w[static_cast<size_t>(f.next[static_cast<size_t>(k)])];
            float& wi = w[static_cast<size_t>(f.at)];
            // Over-relaxation may overshoot; w stays in [0, 1] (below 0 would read as outside).
            const float next = std::clamp(wi + 1.85f * (sum / static_cast<float>(f.count) - wi), 0.0f, 1.0f);
            change = std::max(change, std::abs(next - wi));
            wi = next;
        }
        if (change < 1e-5f) break;
    }
    // Centroids of thin slices of w, and each slice's mean gradient.
    const int bins = std::clamp(static_cast<int>(width / field.voxel()), 4, 80);
    std::vector<glm::dvec2> sum(static_cast<size_t>(bins), glm::dvec2(0.0)), grad(static_cast<size_t>(bins), glm::dvec2(0.0));
    std::vector<int> count(static_cast<size_t>(bins), 0);
    for (const int i : piece) {
        const float wi = w[static_cast<size_t>(i)];
        const size_t bin = static_cast<size_t>(std::clamp(static_cast<int>(std::min(wi, 1.0f) * static_cast<float>(bins)), 0, bins - 1));
        sum[bin] += glm::dvec2(coord(i % side), coord(i / side));
        ++count[bin];
        glm::dvec2 g(0.0);
        for (int axis = 0; axis < 2; ++axis) {
            const int up = neighbour(i, 2 * axis), down = neighbour(i, 2 * axis + 1);
            const int n = (up >= 0) + (down >= 0);
            if (n) g[axis] = ((up >= 0 ? w[static_cast<size_t>(up)] : wi) - (down >= 0 ? w[static_cast<size_t>(down)] : wi)) / (n * h);
        }
        if (glm::length(g) > 0) grad[bin] += glm::normalize(g);
    }
    for (size_t bin = 0; bin < static_cast<size_t>(bins); ++bin)
        if (count[bin] && glm::length(grad[bin]) > 0) {
            s.midline.push_back(glm::vec2(sum[bin] / static_cast<double>(count[bin])));
            const glm::vec2 g = glm::vec2(glm::normalize(grad[bin]));
            s.through.push_back(glm::vec2(-g.y, g.x));  // a right angle on from increasing w: +b where w runs along +n
        }
    for (int pass = 0; pass < 2 && s.midline.size() > 2; ++pass) {
        auto sm = s.midline;
        auto st = s.through;
        for (size_t i = 1; i + 1 < s.midline.size(); ++i) {
            sm[i] = 0.25f * s.midline[i - 1] + 0.5f * s.midline[i] + 0.25f * s.midline[i + 1];
            st[i] = glm::normalize(s.through[i - 1] + 2.0f * s.through[i] + s.through[i + 1]);
        }
        s.midline = sm, s.through = st;
    }
    return s;
}

// A slab's ring: atoms along the section's midline with top and bottom spokes across it, and
// at each end a fan of three crest spokes. Ring order, v ascending: crest of atom 0 (the
// seam, v = 0), over the top to atom m-1, its crest (v = 0.5), back along the bottom.
std::vector<Spoke> slabRing(const LabelField& field, const Lift& lift, glm::vec3& n, int columns, float reach, const Band& band)
{
    Section s = sectionOf(field, lift, reach, band);
    const glm::vec3 sectionAcross = glm::normalize(s.across.x * lift.n + s.across.y * lift.b);
    if (s.midline.size() < 2) {
        s.midline = {glm::vec2(-field.voxel(), 0), glm::vec2(field.voxel(), 0)};
        s.through = {glm::vec2(0, 1), glm::vec2(0, 1)};
    }
    // Extend the midline from its ends along its own direction to the section's boundary.
    const glm::vec2 front = s.midline.front(), back = s.midline.back();
    const glm::vec3 d0 = lift.direction(front, glm::normalize(front - s.midline[1]));
    const glm::vec3 d1 = lift.direction(back, glm::normalize(back - s.midline[s.midline.size() - 2]));
    const float e0 = field.toBoundary(lift.world(front), d0), e1 = field.toBoundary(lift.world(back), d1);
    std::vector<glm::vec3> line{lift.world(front) + e0 * d0}, throughLine{lift.direction(front, s.through.front())};
    for (size_t i = 0; i < s.midline.size(); ++i)
        line.push_back(lift.world(s.midline[i])), throughLine.push_back(lift.direction(s.midline[i], s.through[i]));
    line.push_back(lift.world(back) + e1 * d1);
    throughLine.push_back(lift.direction(back, s.through.back()));
    const Curve mid(line);
    auto throughAt = [&](float a) {
        size_t i = 1;
        while (i + 1 < line.size() && mid.length[i] < a) ++i;
        const float span = mid.length[i] - mid.length[i - 1];
        const float f = span > 0 ? std::clamp((a - mid.length[i - 1]) / span, 0.0f, 1.0f) : 0.0f;
        return glm::normalize(glm::mix(throughLine[i - 1], throughLine[i], f));
    };
    const float inset = 0.12f * mid.total();
    std::vector<glm::vec3> medial, top, bottom, across;
    for (int j = 0; j < columns; ++j) {
        const float a = inset + (mid.total() - 2 * inset) * static_cast<float>(j) / static_cast<float>(columns - 1);
        const glm::vec3 p = mid.at(a), through = throughAt(a);
        const float up = field.toBoundary(p, through), down = field.toBoundary(p, -through);
        medial.push_back(p + 0.5f * (up - down) * through);
        top.push_back(p + up * through);
        bottom.push_back(p - down * through);
        across.push_back(through);
    }
    // The crest fans: from the end atoms' tails to the midline's ends on the boundary, and to
    // the boundary between those and the end atoms' top and bottom tips, so that going round v
    // the tips follow the section's outline in order.
    auto toward = [&](size_t j, const glm::vec3& target) {
        const glm::vec3 d = target - medial[j];
        return glm::length(d) > 1e-6f ? spoke(field, medial[j], glm::normalize(d)) : Spoke{medial[j], medial[j]};
    };
    const size_t last = medial.size() - 1;
    const glm::vec3 crest0 = line.front(), crest1 = line.back();
    std::vector<Spoke> ring{toward(0, crest0), toward(0, 0.5f * (crest0 + top[0]))};
    for (size_t j = 0; j <= last; ++j) ring.push_back({medial[j], top[j]});
    ring.push_back(toward(last, 0.5f * (top[last] + crest1)));
    ring.push_back(toward(last, crest1));
    ring.push_back(toward(last, 0.5f * (crest1 + bottom[last])));
    for (size_t j = last + 1; j-- > 0;) ring.push_back({medial[j], bottom[j]});
    ring.push_back(toward(0, 0.5f * (bottom[0] + crest0)));
    n = sectionAcross;  // the next row starts from this section's across direction
    return ring;
}

// Moves an atom, the spokes of row i that share the tail of spoke k, toward the mean of the
// same atom in the rows either side, and casts each of its spokes m again from there along
// `direction(m)` (a zero vector leaves that spoke). A move that would leave the label moves
// nothing when `outsideStays`, else the spokes turn where they are. Marks the atom's spokes in
// `done`.
template <class Direction>
void moveAtom(MedialModel& model, const std::vector<MedialRow>& before, int i, int k, const LabelField& field, bool outsideStays,
              std::vector<std::uint8_t>& done, Direction direction)
{
    const auto& row = before[static_cast<size_t>(i)].spokes;
    const size_t at = static_cast<size_t>(k);
    const glm::vec3 tail = row[at].tail;
    glm::vec3 moved = 0.25f * (before[static_cast<size_t>(i - 1)].spokes[at].tail + before[static_cast<size_t>(i + 1)].spokes[at].tail) + 0.5f * tail;
    const bool inside = field.at(moved) >= 0.5f;
    if (!inside) moved = tail;
    for (size_t m = 0; m < row.size(); ++m) {
        if (row[m].tail != tail) continue;
        done[m] = 1;
        if (!inside && outsideStays) continue;
        const glm::vec3 d = direction(static_cast<int>(m));
        if (glm::length(d) < 1e-6f) continue;
        const glm::vec3 unit = glm::normalize(d);
        Spoke& sp = model.rows[static_cast<size_t>(i)].spokes[m];
        sp.tail = moved;
        sp.tip = moved + field.toBoundary(moved, unit) * unit;
    }
}

// Where the map still folds (spokes crossing, fit_quality.h), the atoms at the corners of
// each folded cell move toward the mean of their neighbours along u, and their spokes turn
// toward the mean direction of their neighbours along u and around v and are cast again to
// the boundary; a few passes. An atom is the spokes of a row that share a tail (a tube's
// centre, a slab's top, bottom and crest spokes at one point of the sheet): they move together.
// Fewer passes than kRepairPasses: no fold is left (foldScore 0).
constexpr int kRepairPasses = 8;

int repairFolds(MedialModel& model, const LabelField& field)
{
    const int spokes = model.spokesPerRow(), rows = static_cast<int>(model.rows.size());
    int passes = 0;
    for (; passes < kRepairPasses; ++passes) {
        const std::vector<std::uint8_t> folded = foldedCells(model, 2);
        std::vector<std::uint8_t> mark(static_cast<size_t>(rows * spokes), 0);
        bool any = false;
        for (int i = 0; i + 1 < rows; ++i)
            for (int k = 0; k < spokes; ++k) {
                if (!folded[static_cast<size_t>(i * spokes + k)]) continue;
                any = true;
                for (int di = 0; di < 2; ++di)
                    for (int dk = 0; dk < 2; ++dk) mark[static_cast<size_t>((i + di) * spokes + (k + dk) % spokes)] = 1;
            }
        if (!any) break;
        const std::vector<MedialRow> before = model.rows;
        const float strength = 1.0f + 0.5f * static_cast<float>(passes);  // folds that resist are smoothed harder
        auto spokeAt = [&](int i, int k) -> const Spoke& { return before[static_cast<size_t>(i)].spokes[static_cast<size_t>((k + spokes) % spokes)]; };
        auto direction = [&](int i, int k) -> glm::vec3 {
            const glm::vec3 d = spokeAt(i, k).tip - spokeAt(i, k).tail;
            return glm::length(d) > 1e-6f ? glm::normalize(d) : glm::vec3(0.0f);
        };
        for (int i = 1; i + 1 < rows; ++i) {
            std::vector<std::uint8_t> done(static_cast<size_t>(spokes), 0);
            for (int k = 0; k < spokes; ++k) {
                if (!mark[static_cast<size_t>(i * spokes + k)] || done[static_cast<size_t>(k)]) continue;
                moveAtom(model, before, i, k, field, false, done, [&](int m) {
                    glm::vec3 d = direction(i, m);
                    if (mark[static_cast<size_t>(i * spokes + m)])
                        d += strength * (0.5f * (direction(i - 1, m) + direction(i + 1, m)) +
                                         0.25f * (direction(i, m - 1) + direction(i, m + 1)));
                    return d;
                });
            }
        }
    }
    return passes;
}

// The medial locus and its spokes smoothed along u: each atom of an inner row (the spokes of
// the row that share a tail) moves toward the mean of the same atom in the rows either side,
// each spoke turns toward the mean direction of the same spoke there, and is cast again from
// the moved tail. A slab's atoms are placed row by row along each section's own midline, and
// their columns wandered across the sheet from row to row (the putamen's turned 629 degrees in
// all along its 64 mm). Over `sigma` mm whatever the grid: passes of a [1 2 1] / 4 filter along the
// rows, each adding half a row spacing squared to the variance. The rows next to the ends stay:
// their neighbour is the end point, not a row of atoms.
void smoothAlongU(MedialModel& model, const LabelField& field, float sigma)
{
    const int rows = static_cast<int>(model.rows.size()), spokes = model.spokesPerRow();
    if (rows < 5) return;
    auto centre = [&](int i) {
        glm::vec3 sum(0.0f);
        for (const Spoke& sp : model.rows[static_cast<size_t>(i)].spokes) sum += sp.tail;
        return sum / static_cast<float>(spokes);
    };
    float length = 0;
    for (int i = 1; i < rows; ++i) length += glm::length(centre(i) - centre(i - 1));
    const float spacing = std::max(length / static_cast<float>(rows - 1), 1e-3f);
    const int passes = std::min(64, static_cast<int>(std::lround(2.0f * std::pow(sigma / spacing, 2.0f))));
    for (int pass = 0; pass < passes; ++pass) {
        const std::vector<MedialRow> before = model.rows;
        for (int i = 2; i + 2 < rows; ++i) {
            std::vector<std::uint8_t> done(static_cast<size_t>(spokes), 0);
            for (int k = 0; k < spokes; ++k) {
                if (done[static_cast<size_t>(k)]) continue;
                moveAtom(model, before, i, k, field, true, done, [&](int m) {
                    auto direction = [&](int r) {
                        const Spoke& o = before[static_cast<size_t>(r)].spokes[static_cast<size_t>(m)];
                        const glm::vec3 v = o.tip - o.tail;
                        return glm::length(v) > 1e-6f ? glm::normalize(v) : glm::vec3(0.0f);
                    };
                    return 0.25f * (direction(i - 1) + direction(i + 1)) + 0.5f * direction(i);
                });
            }
        }
    }
}

// How much a model folds, for choosing between two fits of one object: the share of the map's
// samples of the minority sign and the share of the boundary's faces that surfaceDefects names.
double foldScore(const MedialModel& model, const std::vector<std::uint8_t>& faces)
{
    size_t bad = 0;
    for (const auto f : faces) bad += f;
    return mapFoldShare(model, 2) + (faces.empty() ? 0.0 : static_cast<double>(bad) / static_cast<double>(faces.size()));
}

// Fold shares closer than this are a tie, and one below it is none: a face of no area reads as
// 10^-7.
constexpr double kFoldTie = 1e-5;

// A fit of an object with how much it folds (foldScore), its winding-number probes (what
// fit_quality reports, measured when needed) and its locus's turning, to choose between fits.
struct Candidate {
    MedialModel model;
    Mesh boundary;  // t = 1 at density 2: what the score and the probes read
    std::optional<std::vector<std::uint8_t>> defects;  // its faces', once asked for
    double score = 0;
    std::optional<double> probed;
    double turning = 0;
    bool lifted = false;     // a slab's sections follow u's level sets
    float smoothing = 1.0f;  // the share of the smoothing along u it was made with

    // `repaired`: the model came out of repairFolds with no fold left, so its score is 0.
    Candidate(MedialModel m, bool repaired)
        : model(std::move(m)), boundary(model.surface(1.0f, 2)), turning(medialCurves(model).turning)
    {
        if (!repaired) score = foldScore(model, faceDefects());
    }
    const std::vector<std::uint8_t>& faceDefects()
    {
        if (!defects) defects = surfaceDefects(boundary);
        return *defects;
    }
    double probes(float voxel)
    {
        if (!probed) probed = foldedShare(boundary, faceDefects(), 0.05f * voxel);
        return *probed;
    }
    bool foldFree(float voxel) { return score <= kFoldTie && probes(voxel) <= kFoldTie; }
};

// The better of two fits of one object: the one that folds less, by the map and the boundary's
// defects, then by the probes; or, folding as little, whose locus turns less.
bool firstBetter(Candidate& a, Candidate& b, float voxel)
{
    if (std::abs(a.score - b.score) > kFoldTie) return a.score < b.score;
    if (std::abs(a.probes(voxel) - b.probes(voxel)) > kFoldTie) return a.probes(voxel) < b.probes(voxel);
    return !(b.turning < a.turning);
}

Candidate better(Candidate a, Candidate b, float voxel) { return firstBetter(a, b, voxel) ? std::move(a) : std::move(b); }

// The grid a request leaves open (0), from the object's size: its length along the inside
// (geodesic), and its spread across (second principal axis) and through (third), each
// standard deviation being width / sqrt(12) for an even slab and radius / 2 for a round tube.
FitRequest sized(FitRequest r, const LabelField& field, float length, const std::vector<glm::vec3>& points,
                 const glm::vec3& mean, const std::array<glm::vec3, 3>& axes, glm::ivec2 shift)
{
    double s1 = 0, s2 = 0;
    for (const auto& p : points) {
        s1 += std::pow(glm::dot(p - mean, axes[1]), 2.0f);
        s2 += std::pow(glm::dot(p - mean, axes[2]), 2.0f);
    }
    const float voxel = field.voxel(), n = static_cast<float>(points.size());
    const float width = 3.46f * std::sqrt(static_cast<float>(s1) / n);
    const float radius = std::sqrt(static_cast<float>(s1 + s2) / n) * 1.41f;  // both across axes
    auto clamp = [](float x, int lo, int hi) { return std::clamp(static_cast<int>(std::lround(x)), lo, hi); };
    // `shift`: rows and columns (a tube's spokes) more or fewer than the size gives (nearGrids).
    if (r.rows <= 0) r.rows = clamp(length / (2.0f * voxel), 8, 40) + shift.x;
    if (r.kind == MedialKind::Slab && r.columns <= 0) r.columns = clamp(width / (2.5f * voxel), 4, 16) + shift.y;
    if (r.kind == MedialKind::Tube) r.columns = 1;
    if (r.spokes <= 0) r.spokes = clamp(6.2832f * radius / (1.5f * voxel), 12, 32) + (r.kind == MedialKind::Tube ? shift.y : 0);
    return r;
}

// A sheet's ends are faces, not points: the 3 % of its voxels farthest along its long axis
// at each end, u held at 0 and 1 over them. A plate cut from a larger structure (an atlas's
// corpus callosum body) has flat ends whose corners a geodesic diameter would run between,
// diagonally, with slivers for its first sections.
Ends sheetEnds(const ObjectGrid& o, const std::vector<glm::vec3>& points, const glm::vec3& mean, const glm::vec3& axis)
{
    std::vector<float> along;
    for (const auto& p : points) along.push_back(glm::dot(p - mean, axis));
    std::vector<float> sorted = along;
    const size_t k = sorted.size() * 3 / 100;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(k), sorted.end());
    const float lo = sorted[k];
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() - 1 - k), sorted.end());
    const float hi = sorted[sorted.size() - 1 - k];
    std::vector<int> a, b;
    for (size_t i = 0; i < along.size(); ++i) {
        if (along[i] <= lo) a.push_back(static_cast<int>(i));
        if (along[i] >= hi) b.push_back(static_cast<int>(i));
    }
    Ends e;
    e.fromA = geodesic(o, a);
    e.fromB = geodesic(o, b);
    const int ca = centreOf(o, [&](size_t i) { return along[i] <= lo; }), cb = centreOf(o, [&](size_t i) { return along[i] >= hi; });
    e.a = o.world(ca);
    e.b = o.world(cb);
    e.length = e.fromA[static_cast<size_t>(cb)];
    return e;
}

// Two fits of one structure in two scans (an atlas and a patient) must give corresponding
// (u, v, t): colour transfer reads one through the other. The principal axes' signs and the
// order of the ends are arbitrary to the algorithms that find them, so both are fixed by the
// world: each axis turned to have its largest component positive (the putamen's long axis then
// runs to posterior, LPS +y, in every brain), the third made right-handed, and u = 0 at the end
// the first axis points away from. Poses turned by 45 degrees or more from each other can still
// differ; docs/medial.md.
void signByWorld(std::array<glm::vec3, 3>& axes)
{
    for (int i = 0; i < 2; ++i) {
        glm::vec3& a = axes[static_cast<size_t>(i)];
        const glm::vec3 m = glm::abs(a);
        const int largest = m.x >= m.y && m.x >= m.z ? 0 : m.y >= m.z ? 1 : 2;
        if (a[largest] < 0) a = -a;
    }
    axes[2] = glm::cross(axes[0], axes[1]);
}

Ends orientedAlong(Ends e, const glm::vec3& axis)
{
    if (glm::dot(e.b - e.a, axis) < 0) {
        std::swap(e.a, e.b);
        std::swap(e.fromA, e.fromB);
    }
    return e;
}

// A fit `like` a reference model of the same structure (an atlas's): the ends are the object's
// voxels nearest the reference's end points, and the frame starts along the reference's first
// spoke, so the two models' (u, v, t) correspond as nearly as the shapes allow (colour transfer).
Ends endsLike(const ObjectGrid& o, const MedialModel& like)
{
    auto nearest = [&](const glm::vec3& p) {
        int best = 0;
        float d = 1e30f;
        for (size_t i = 0; i < o.voxels.size(); ++i)
            if (const float di = glm::length(o.world(static_cast<int>(i)) - p); di < d) d = di, best = static_cast<int>(i);
        return best;
    };
    const int a = nearest(like.rows.front().spokes.front().tail), b = nearest(like.rows.back().spokes.front().tail);
    Ends e;
    e.fromA = geodesic(o, {a});
    e.fromB = geodesic(o, {b});
    e.length = e.fromA[static_cast<size_t>(b)];
    e.a = o.world(a);
    e.b = o.world(b);
    return e;
}

glm::vec3 firstSpokeOf(const MedialModel& like)
{
    const Spoke& s = like.rows[1].spokes.front();
    const glm::vec3 d = s.tip - s.tail;
    return glm::length(d) > 1e-6f ? glm::normalize(d) : glm::vec3(1, 0, 0);
}

// Smoothed along u over `sigma` mm and its folds repaired. Smoothing a sheet that curves
// across (a calcarine cortex) can cross its spokes: where the smoothed model still folds after
// repair (by foldScore or the probes), half the smoothing and then none are tried, repaired
// alike, and the better kept. Over 2.5 voxels for a tube's centre line, 4 for a slab's atoms,
// whose columns wander more (docs/medial.md: the values tried).
Candidate smoothedAndRepaired(const MedialModel& rough, const LabelField& field, float sigma, std::optional<float> only)
{
    std::optional<Candidate> best;
    for (const float share : {1.0f, 0.5f, 0.0f}) {
        if (only && share != *only) continue;
        MedialModel model = rough;
        if (share > 0) smoothAlongU(model, field, share * sigma);
        const int repairs = repairFolds(model, field);
        if (share < 1) model.note = share > 0 ? "smoothed along u over half the usual length: smoothing folded it more"
                                              : "not smoothed along u: smoothing folded it more";
        if (repairs > 0) model.note = (model.note.empty() ? "" : model.note + "; ") + "folds repaired in " + std::to_string(repairs) + " passes";
        Candidate next(std::move(model), repairs < kRepairPasses);
        next.smoothing = share;
        best = best ? better(std::move(*best), std::move(next), field.voxel()) : std::move(next);
        if (best->foldFree(field.voxel())) break;
    }
    return std::move(*best);
}

// What a fit between two ends needs whatever its grid: u along the object, u anywhere in it,
// and the axis through its sections. A tube's axis is smoothed over half its radius (volume /
// length as a disc): it cannot bend on a shorter scale, and the slices' centroids wobble by a
// fraction of a voxel, which a row every two voxels read as turns of 15 degrees. A slab's
// sections need the axis's turns.
struct Path {
    float length;  // between the ends, along the inside
    std::vector<float> u;
    Harmonic harmonic;
    Axis axis;

    Path(const LabelField& field, MedialKind kind, const ObjectGrid& o, const Ends& ends)
        : length(ends.length), u(alongObject(o, ends.fromA, ends.fromB, 1.01f * field.voxel())), harmonic(o, u),
          axis(objectAxis(field, o, u, ends.length, ends.a, ends.b, smoothing(field, kind, o, ends), kind))
    {
    }
    static float smoothing(const LabelField& field, MedialKind kind, const ObjectGrid& o, const Ends& ends)
    {
        const glm::dvec3 h = o.grid.spacing;
        const float radius = std::sqrt(static_cast<float>(static_cast<double>(o.voxels.size()) * h.x * h.y * h.z) /
                                       (kPi * std::max(ends.length, field.voxel())));
        return kind == MedialKind::Tube ? std::clamp(0.5f * radius, field.voxel(), 4.0f * field.voxel()) : 0.0f;
    }
};

// How a fit departs from the default one (nearGrids): `shift` rows and columns (a tube's
// spokes) more or fewer than the size gives; only planar (false) or level-set (true)
// sections, else both tried; only that share of the smoothing along u, else the ladder of
// smoothedAndRepaired.
struct Variant {
    glm::ivec2 shift{0, 0};
    std::optional<bool> sections;
    std::optional<float> smoothing;
};

// The model along the path between two ends, at the grid the request and the object's size give.
Candidate fitBetween(const LabelField& field, const FitRequest& request, const ObjectGrid& o, const Path& path,
                     const std::vector<glm::vec3>& points, const glm::vec3& mean, const std::array<glm::vec3, 3>& axes,
                     const glm::vec3& start, const Variant& variant)
{
    const std::vector<float>& u = path.u;
    const Harmonic& harmonic = path.harmonic;
    const Axis& axis = path.axis;
    const Curve& curve = axis.curve;
    float reach = 0;
    for (const auto& p : points) reach = std::max(reach, glm::length(p - mean));
    const FitRequest r = sized(request, field, path.length, points, mean, axes, variant.shift);
    std::vector<float> along, level;
    for (int i = 0; i < r.rows; ++i) {
        along.push_back(rowPosition(i, r.rows) * curve.total());
        level.push_back(axis.levelAt(along.back()));
    }
    // The frame is carried along the curve (parallel transport): it turns only as the curve
    // does, whatever the object's pose. It starts across the sheet (`start`: the second
    // principal axis, or the reference model's own first spoke). A slab's sections are cut
    // along u's level sets (`lifted`) or in their planes.
    auto rows = [&](bool lifted) {
        MedialModel model;
        model.kind = r.kind;
        model.grid = {r.rows, r.kind == MedialKind::Slab ? r.columns : 1};
        const int around = r.kind == MedialKind::Slab ? 2 * r.columns + 6 : r.spokes;
        glm::vec3 n = start;
        for (int i = 0; i < r.rows; ++i) {
            const float s = along[static_cast<size_t>(i)];
            const glm::vec3 c = curve.at(s), t = axis.normalAt(s);
            glm::vec3 across = n - glm::dot(n, t) * t;
            if (glm::length(across) < 1e-4f) across = glm::cross(t, axes[2]);
            n = glm::normalize(across);
            const glm::vec3 b = glm::cross(t, n);
            MedialRow row;
            row.u = s / curve.total();
            const size_t at = static_cast<size_t>(i);
            const Band band{&harmonic, i > 0 ? 0.5f * (level[at - 1] + level[at]) : 0.0f,
                            at + 1 < level.size() ? 0.5f * (level[at] + level[at + 1]) : 1.0f};
            if (i == 0 || i == r.rows - 1) {
                row.spokes.assign(static_cast<size_t>(around), Spoke{c, c});
            } else if (r.kind == MedialKind::Tube) {
                row.spokes = tubeRing(field, c, n, b, r.spokes);
            } else {
                // The voxels within a voxel of the level: u changes by about dLevel/ds per mm.
                const float slope = std::abs(axis.levelAt(s + field.voxel()) - axis.levelAt(s - field.voxel())) / (2 * field.voxel());
                const Lift lift = lifted && i >= 2 && i + 2 < r.rows
                                      ? levelSurface(o, u, level[at], std::max(slope, 1e-4f) * field.voxel(), c, n, b, t, field.voxel())
                                      : Lift{c, n, b, t};
                row.spokes = slabRing(field, lift, n, r.columns, 2.0f * reach, band);
            }
            model.rows.push_back(std::move(row));
        }
        return model;
    };
    const float sigma = (r.kind == MedialKind::Slab ? 4.0f : 2.5f) * field.voxel();
    const auto fit = [&](bool lifted) {
        Candidate c = smoothedAndRepaired(rows(lifted), field, sigma, variant.smoothing);
        c.lifted = lifted;
        return c;
    };
    if (r.kind == MedialKind::Tube) return fit(false);
    if (variant.sections) return fit(*variant.sections);
    // Planar sections are the better fit of some sheets, level-set sections of others
    // (docs/medial.md): both, on two threads, and the better kept.
    auto planar = std::async(std::launch::async, fit, false);
    Candidate lifted = fit(true);
    return better(planar.get(), std::move(lifted), field.voxel());
}

// A fit at the grid sized from the object that still folds a little (a cell near a cap that the
// repair cannot open) often does not at a grid a row or a spoke away: the eight grids nearest
// it are tried, two at a time, with the ends, (a slab's) sections and smoothing that won, until one is
// fold-free, and the best kept. Rows (x) and columns or a tube's spokes (y) more or fewer; only
// what the request leaves to the size, and not for larger folds (a long gyrus's), which no grid
// near undoes and whose fits are the slowest (docs/medial.md).
constexpr double kSliver = 0.005;
const std::array<glm::ivec2, 8> kNearGrids{{{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {2, 0}, {-2, 0}, {1, 1}, {1, -1}}};

Candidate nearGrids(Candidate best, const FitRequest& request, float voxel, const std::function<Candidate(glm::ivec2)>& fit)
{
    const bool rows = request.rows <= 0, across = (request.kind == MedialKind::Slab ? request.columns : request.spokes) <= 0;
    if (!rows || best.foldFree(voxel) || best.score + best.probes(voxel) > kSliver) return best;
    auto gridOf = [](const MedialModel& m) {
        return std::to_string(m.grid.x) + " x " + std::to_string(m.kind == MedialKind::Slab ? m.grid.y : m.spokesPerRow());
    };
    const std::string sized = gridOf(best.model);
    std::vector<glm::ivec2> grids;
    for (const glm::ivec2& g : kNearGrids)
        if (across || g.y == 0) grids.push_back(g);
    for (size_t i = 0; i < grids.size() && !best.foldFree(voxel); i += 2) {
        std::future<Candidate> second;
        if (i + 1 < grids.size()) second = std::async(std::launch::async, fit, grids[i + 1]);
        best = better(std::move(best), fit(grids[i]), voxel);
        if (second.valid()) best = better(std::move(best), second.get(), voxel);
    }
    const std::string now = gridOf(best.model);
    if (now != sized) best.model.note = (best.model.note.empty() ? "" : best.model.note + "; ") + "grid " + now + ": the " + sized + " sized from the object folded";
    return best;
}

}  // namespace

MedialModel fitMedial(const LabelField& field, const FitRequest& request)
{
    const ObjectGrid o = objectGrid(field);
    if (o.voxels.size() < 27)
        throw IoError("label " + std::to_string(field.value()) + " has " + std::to_string(o.voxels.size()) +
                      " voxels: too few to fit a medial model");
    std::vector<glm::vec3> points;
    for (size_t i = 0; i < o.voxels.size(); ++i) points.push_back(o.world(static_cast<int>(i)));
    glm::vec3 mean;
    auto axes = principalAxes(points, mean);
    signByWorld(axes);
    const auto along = [&](const Path& path, const glm::vec3& start, const Variant& variant = {}) {
        return fitBetween(field, request, o, path, points, mean, axes, start, variant);
    };
    // A sheet may end in points (a lens) or in faces (a plate cut from a larger structure):
    // both are fitted, side by side, and the better kept (it folds less, or turns less).
    const Ends pointEnds = orientedAlong(objectEnds(o), axes[0]);
    std::optional<Path> facePath;
    std::future<Candidate> faces;
    if (request.kind == MedialKind::Slab)
        faces = std::async(std::launch::async, [&] {
            facePath.emplace(field, request.kind, o, orientedAlong(sheetEnds(o, points, mean, axes[0]), axes[0]));
            return along(*facePath, axes[1]);
        });
    const Path pointPath(field, request.kind, o, pointEnds);
    Candidate best = along(pointPath, axes[1]);
    const Path* path = &pointPath;
    if (faces.valid()) {
        Candidate other = faces.get();
        if (!firstBetter(best, other, field.voxel())) best = std::move(other), path = &*facePath;
    }
    if (!request.like) {
        const bool lifted = best.lifted;
        const float smoothing = best.smoothing;
        return nearGrids(std::move(best), request, field.voxel(), [&](glm::ivec2 shift) { return along(*path, axes[1], {shift, lifted, smoothing}); })
            .model;
    }
    // Fitted like a reference: its ends, unless following them folds the map more (a slab whose
    // reference ended in faces, say); then the fit alone, whose ends are the ones nearer the
    // reference's.
    const Path likePath(field, request.kind, o, endsLike(o, *request.like));
    MedialModel like = along(likePath, request.kind == MedialKind::Tube ? firstSpokeOf(*request.like) : axes[1]).model;
    if (mapFoldShare(like, 2) <= mapFoldShare(best.model, 2) + 0.005) return like;
    best.model.note = (best.model.note.empty() ? "" : best.model.note + "; ") + "fitted alone: following the reference's ends folded the map";
    return std::move(best.model);
}

}  // namespace mgr
