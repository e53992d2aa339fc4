#include "runtime/model/synthesis.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

#include "runtime/base/progress.h"

namespace mgr {
namespace {

// ---- Deterministic random numbers (std:: distributions differ between standard libraries).

std::uint64_t mix64(std::uint64_t x)
{
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

// [0, 1) from a seed and a counter.
double unitRandom(std::uint32_t seed, std::uint64_t counter) { return static_cast<double>(mix64(mix64(seed) ^ counter) >> 11) * 0x1.0p-53; }

int randomBelow(std::uint32_t seed, std::uint64_t counter, int n) { return std::min(n - 1, static_cast<int>(unitRandom(seed, counter) * n)); }

float smoothstep(float from, float to, float x)
{
    if (to <= from) return x < from ? 0.0f : 1.0f;
    const float t = std::clamp((x - from) / (to - from), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

int wrapIndex(int i, int n) { return ((i % n) + n) % n; }

// ---- Exemplar resampling

// `e` area-averaged to w x h (each no larger than the original).
Exemplar shrinkTo(const Exemplar& e, int w, int h)
{
    Exemplar out{w, h, e.channels, std::vector<float>(static_cast<size_t>(w) * static_cast<size_t>(h) * static_cast<size_t>(e.channels), 0.0f)};
    const double sx = static_cast<double>(e.width) / w, sy = static_cast<double>(e.height) / h;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double x0 = x * sx, x1 = (x + 1) * sx, y0 = y * sy, y1 = (y + 1) * sy;
            std::vector<double> sum(static_cast<size_t>(e.channels), 0.0);
            double total = 0;
            for (int j = static_cast<int>(y0); j < std::min(e.height, static_cast<int>(std::ceil(y1))); ++j) {
                const double wy = std::min(y1, j + 1.0) - std::max(y0, static_cast<double>(j));
                for (int i = static_cast<int>(x0); i < std::min(e.width, static_cast<int>(std::ceil(x1))); ++i) {
                    const double wgt = wy * (std::min(x1, i + 1.0) - std::max(x0, static_cast<double>(i)));
                    if (wgt <= 0) continue;
                    for (int c = 0; c < e.channels; ++c) sum[static_cast<size_t>(c)] += wgt * e.at(i, j, c);
                    total += wgt;
                }
            }
            for (int c = 0; c < e.channels; ++c)
                out.values[(static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)) * static_cast<size_t>(e.channels) + static_cast<size_t>(c)] =
                    static_cast<float>(sum[static_cast<size_t>(c)] / total);
        }
    return out;
}

int levelSize(int finest, int levels, int level) { return std::max(1, static_cast<int>(std::lround(finest / std::ldexp(1.0, levels - 1 - level)))); }

Exemplar exemplarLevel(const Exemplar& e, int levels, int level)
{
    if (level == levels - 1) return e;
    return shrinkTo(e, levelSize(e.width, levels, level), levelSize(e.height, levels, level));
}

// ---- PCA: cyclic Jacobi on the symmetric covariance (no Eigen in the build).

// Eigenvectors of the symmetric n x n matrix `a` (row-major, destroyed), as rows, by eigenvalue descending.
std::vector<double> eigenvectors(std::vector<double>& a, int n)
{
    const auto at = [n](int r, int c) { return static_cast<size_t>(r) * static_cast<size_t>(n) + static_cast<size_t>(c); };
    std::vector<double> v(static_cast<size_t>(n) * static_cast<size_t>(n), 0.0);
    for (int i = 0; i < n; ++i) v[at(i, i)] = 1.0;
    for (int sweep = 0; sweep < 50; ++sweep) {
        double off = 0, diag = 0;
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) (i == j ? diag : off) += a[at(i, j)] * a[at(i, j)];
        if (off <= 1e-22 * std::max(diag, 1e-300)) break;
        for (int p = 0; p < n - 1; ++p)
            for (int q = p + 1; q < n; ++q) {
                const double apq = a[at(p, q)];
                if (std::abs(apq) < 1e-300) continue;
                // The rotation that zeroes a[p][q] (Golub & Van Loan, Alg. 8.4.1).
                const double tau = (a[at(q, q)] - a[at(p, p)]) / (2.0 * apq);
                const double t = (tau >= 0 ? 1.0 : -1.0) / (std::abs(tau) + std::sqrt(1.0 + tau * tau));
                const double c = 1.0 / std::sqrt(1.0 + t * t), s = t * c;
                for (int k = 0; k < n; ++k) {
                    const double akp = a[at(k, p)], akq = a[at(k, q)];
                    a[at(k, p)] = c * akp - s * akq, a[at(k, q)] = s * akp + c * akq;
                }
                for (int k = 0; k < n; ++k) {
                    const double apk = a[at(p, k)], aqk = a[at(q, k)];
                    a[at(p, k)] = c * apk - s * aqk, a[at(q, k)] = s * apk + c * aqk;
                }
                for (int k = 0; k < n; ++k) {
                    const double vkp = v[at(k, p)], vkq = v[at(k, q)];
                    v[at(k, p)] = c * vkp - s * vkq, v[at(k, q)] = s * vkp + c * vkq;
                }
            }
    }
    std::vector<int> order(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) order[static_cast<size_t>(i)] = i;
    std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return a[at(x, x)] > a[at(y, y)]; });
    std::vector<double> rows(v.size());
    for (int r = 0; r < n; ++r)
        for (int k = 0; k < n; ++k) rows[at(r, k)] = v[at(k, order[static_cast<size_t>(r)])];
    return rows;
}

// ---- The observation matrix, reduced and clustered

// What one level searches: every exemplar neighbourhood (the N x N windows that lie wholly inside
// an exemplar: no edge is invented), projected on the first d principal axes, plus the category
// coordinate when there are two exemplars, grouped by k-means cluster.
struct Observations {
    int kernel = 0, channels = 0, D = 0, d = 0, dims = 0;
    float categoryScale = 0;           // weight * sqrt(D); 0 for one exemplar
    std::vector<float> basis;          // d x D, rows are principal axes
    std::vector<float> projectedMean;  // basis * mean, d
    std::vector<float> coords;         // P x dims, sorted by cluster
    std::vector<float> windows;        // P x D: each observation's window as it is
    std::vector<float> centres;        // K x dims
    std::vector<int> start;            // K + 1: cluster k is [start[k], start[k + 1])
    };

// The raw D-vectors of every interior window of every exemplar, and their categories.
struct RawObservations {
    std::vector<float> values, category;
};

RawObservations gatherWindows(const std::vector<Exemplar>& exemplars, int kernel)
{
    RawObservations raw;
    const int r = kernel / 2;
    for (size_t i = 0; i < exemplars.size(); ++i) {
        const Exemplar& e = exemplars[i];
        for (int y = r; y < e.height - r; ++y)
            for (int x = r; x < e.width - r; ++x) {
                for (int dv = -r; dv <= r; ++dv)
                    for (int du = -r; du <= r; ++du)
                        for (int c = 0; c < e.channels; ++c) raw.values.push_back(e.at(x + du, y + dv, c));
                raw.category.push_back(static_cast<float>(i));
            }
    }
    return raw;
}

// The first d principal axes of the rows of `values` (P x D), and the mean.
void principalAxes(const std::vector<float>& values, int D, int d, Observations& o, std::vector<double>& mean)
{
    const size_t P = values.size() / static_cast<size_t>(D);
    mean.assign(static_cast<size_t>(D), 0.0);
    for (size_t p = 0; p < P; ++p)
        for (int j = 0; j < D; ++j) mean[static_cast<size_t>(j)] += values[p * static_cast<size_t>(D) + static_cast<size_t>(j)];
    for (double& m : mean) m /= static_cast<double>(P);
    std::vector<double> cov(static_cast<size_t>(D) * static_cast<size_t>(D), 0.0), row(static_cast<size_t>(D));
    for (size_t p = 0; p < P; ++p) {
        for (int j = 0; j < D; ++j) row[static_cast<size_t>(j)] = values[p * static_cast<size_t>(D) + static_cast<size_t>(j)] - mean[static_cast<size_t>(j)];
        for (int a = 0; a < D; ++a)
            for (int b = a; b < D; ++b) cov[static_cast<size_t>(a * D + b)] += row[static_cast<size_t>(a)] * row[static_cast<size_t>(b)];
    }
    for (int a = 0; a < D; ++a)
        for (int b = 0; b < a; ++b) cov[static_cast<size_t>(a * D + b)] = cov[static_cast<size_t>(b * D + a)];
    const std::vector<double> axes = eigenvectors(cov, D);
    o.basis.assign(axes.begin(), axes.begin() + static_cast<long>(d) * D);
    o.projectedMean.assign(static_cast<size_t>(d), 0.0f);
    for (int k = 0; k < d; ++k) {
        double s = 0;
        for (int j = 0; j < D; ++j) s += axes[static_cast<size_t>(k * D + j)] * mean[static_cast<size_t>(j)];
        o.projectedMean[static_cast<size_t>(k)] = static_cast<float>(s);
    }
}

float squaredDistance(const float* a, const float* b, int n)
{
    float s = 0;
    for (int i = 0; i < n; ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
    return s;
}

// k-means (Lloyd, k-means++ seeding) of P points of `dims` coordinates; returns each point's cluster.
std::vector<int> kMeans(const std::vector<float>& points, int dims, int K, std::uint32_t seed, std::vector<float>& centres)
{
    const int P = static_cast<int>(points.size()) / dims;
    const auto point = [&](int i) { return points.data() + static_cast<size_t>(i) * static_cast<size_t>(dims); };
    const float* first = point(randomBelow(seed, 0, P));
    centres.assign(first, first + dims);
    std::vector<float> nearest(static_cast<size_t>(P), std::numeric_limits<float>::max());
    for (int k = 1; k < K; ++k) {
        const float* last = centres.data() + static_cast<size_t>(k - 1) * static_cast<size_t>(dims);
        double total = 0;
        for (int i = 0; i < P; ++i) total += nearest[static_cast<size_t>(i)] = std::min(nearest[static_cast<size_t>(i)], squaredDistance(point(i), last, dims));
        double pick = unitRandom(seed, static_cast<std::uint64_t>(k)) * total;
        int chosen = P - 1;
        for (int i = 0; i < P && pick >= 0; ++i) (pick -= nearest[static_cast<size_t>(i)]) < 0 ? chosen = i : 0;
        centres.insert(centres.end(), point(chosen), point(chosen) + dims);
    }
    std::vector<int> label(static_cast<size_t>(P), 0);
    for (int round = 0; round < 12; ++round) {
        for (int i = 0; i < P; ++i) {
            float best = std::numeric_limits<float>::max();
            for (int k = 0; k < K; ++k) {
                const float dk = squaredDistance(point(i), centres.data() + static_cast<size_t>(k) * static_cast<size_t>(dims), dims);
                if (dk < best) best = dk, label[static_cast<size_t>(i)] = k;
            }
        }
        std::vector<double> sum(centres.size(), 0.0);
        std::vector<int> n(static_cast<size_t>(K), 0);
        for (int i = 0; i < P; ++i) {
            const int k = label[static_cast<size_t>(i)];
            ++n[static_cast<size_t>(k)];
            for (int j = 0; j < dims; ++j) sum[static_cast<size_t>(k * dims + j)] += point(i)[j];
        }
        for (int k = 0; k < K; ++k)  // an empty cluster keeps its centre
            for (int j = 0; j < dims && n[static_cast<size_t>(k)] > 0; ++j)
                centres[static_cast<size_t>(k * dims + j)] = static_cast<float>(sum[static_cast<size_t>(k * dims + j)] / n[static_cast<size_t>(k)]);
    }
    return label;
}

// Projects `values` (D) on the axes: out gets d coordinates.
void project(const Observations& o, const float* values, float* out)
{
    for (int k = 0; k < o.d; ++k) {
        const float* axis = o.basis.data() + static_cast<size_t>(k) * static_cast<size_t>(o.D);
        float s = 0;
        for (int j = 0; j < o.D; ++j) s += axis[j] * values[j];
        out[k] = s - o.projectedMean[static_cast<size_t>(k)];
    }
}

Observations buildObservations(const std::vector<Exemplar>& exemplars, const SynthesisParams& p)
{
    Observations o;
    o.kernel = p.kernel;
    o.channels = exemplars.front().channels;
    o.D = p.kernel * p.kernel * o.channels;
    o.d = std::min(p.components, o.D);
    o.dims = o.d + (exemplars.size() > 1 ? 1 : 0);
    o.categoryScale = exemplars.size() > 1 ? p.blend.weight * std::sqrt(static_cast<float>(o.D)) : 0.0f;
    const RawObservations raw = gatherWindows(exemplars, p.kernel);
    std::vector<double> mean;
    principalAxes(raw.values, o.D, o.d, o, mean);
    const int P = static_cast<int>(raw.category.size());
    std::vector<float> coords(static_cast<size_t>(P) * static_cast<size_t>(o.dims));
    for (int i = 0; i < P; ++i) {
        float* c = coords.data() + static_cast<size_t>(i) * static_cast<size_t>(o.dims);
        project(o, raw.values.data() + static_cast<size_t>(i) * static_cast<size_t>(o.D), c);
        if (o.dims > o.d) c[o.d] = o.categoryScale * raw.category[static_cast<size_t>(i)];
    }
    const int K = std::clamp(p.clusters, 1, P);
    const std::vector<int> label = kMeans(coords, o.dims, K, p.seed, o.centres);
    // Counting sort by cluster, stable, so the order depends on nothing but the data.
    o.start.assign(static_cast<size_t>(K) + 1, 0);
    for (int l : label) ++o.start[static_cast<size_t>(l) + 1];
    for (int k = 0; k < K; ++k) o.start[static_cast<size_t>(k) + 1] += o.start[static_cast<size_t>(k)];
    std::vector<int> next(o.start.begin(), o.start.end() - 1);
    o.coords.resize(coords.size());
    o.windows.resize(raw.values.size());
    for (int i = 0; i < P; ++i) {
        const int to = next[static_cast<size_t>(label[static_cast<size_t>(i)])]++;
        std::copy_n(coords.begin() + static_cast<long>(i) * o.dims, o.dims, o.coords.begin() + static_cast<long>(to) * o.dims);
        std::copy_n(raw.values.begin() + static_cast<long>(i) * o.D, o.D, o.windows.begin() + static_cast<long>(to) * o.D);
    }
    return o;
}

struct Match {
    int index = 0;
    float distance = 0;  // squared
};

// The nearest observation to `q` among the `probes` clusters whose centres are nearest.
Match nearest(const Observations& o, const float* q, int probes)
{
    const int K = static_cast<int>(o.start.size()) - 1;
    constexpr int kMaxProbes = 8;
    probes = std::min({probes, K, kMaxProbes});
    int best[kMaxProbes];
    float bestD[kMaxProbes];
    for (int i = 0; i < probes; ++i) best[i] = -1, bestD[i] = std::numeric_limits<float>::max();
    for (int k = 0; k < K; ++k) {
        float dk = squaredDistance(q, o.centres.data() + static_cast<size_t>(k) * static_cast<size_t>(o.dims), o.dims);
        int kk = k;
        for (int i = 0; i < probes; ++i)  // insertion into the short sorted list
            if (dk < bestD[i]) std::swap(dk, bestD[i]), std::swap(kk, best[i]);
    }
    Match m{0, std::numeric_limits<float>::max()};
    for (int i = 0; i < probes; ++i)
        for (int j = o.start[static_cast<size_t>(best[i])]; j < o.start[static_cast<size_t>(best[i]) + 1]; ++j) {
            const float dj = squaredDistance(q, o.coords.data() + static_cast<size_t>(j) * static_cast<size_t>(o.dims), o.dims);
            if (dj < m.distance) m = {j, dj};
        }
    return m;
}

// ---- The solution: a periodic n^3 volume of `channels` values per voxel

struct Solid {
    int n = 0, channels = 1;
    std::vector<float> v;  // ((z * n + y) * n + x) * channels + c
    float* at(int x, int y, int z) { return v.data() + ((static_cast<size_t>(z) * static_cast<size_t>(n) + static_cast<size_t>(y)) * static_cast<size_t>(n) + static_cast<size_t>(x)) * static_cast<size_t>(channels); }
    const float* at(int x, int y, int z) const { return const_cast<Solid*>(this)->at(x, y, z); }
};

// c(p) at voxel column x: how much of exemplar B.
float categoryAt(const SynthesisParams& p, int x, int n) { return smoothstep(p.blend.from, p.blend.to, (static_cast<float>(x) + 0.5f) / static_cast<float>(n)); }

// Noise drawn from the exemplars' pixels: each voxel a random pixel, of B with probability c(p).
Solid initialSolid(const std::vector<Exemplar>& exemplars, const SynthesisParams& p, int n)
{
    Solid s{n, exemplars.front().channels, {}};
    s.v.resize(static_cast<size_t>(n) * static_cast<size_t>(n) * static_cast<size_t>(n) * static_cast<size_t>(s.channels));
    for (int z = 0; z < n; ++z)
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                const std::uint64_t voxel = (static_cast<std::uint64_t>(z) * static_cast<std::uint64_t>(n) + static_cast<std::uint64_t>(y)) * static_cast<std::uint64_t>(n) + static_cast<std::uint64_t>(x);
                const bool b = exemplars.size() > 1 && unitRandom(p.seed, 3 * voxel + 1000) < categoryAt(p, x, n);
                const Exemplar& e = exemplars[b ? 1 : 0];
                const int px = randomBelow(p.seed, 3 * voxel + 1001, e.width), py = randomBelow(p.seed, 3 * voxel + 1002, e.height);
                for (int c = 0; c < s.channels; ++c) s.at(x, y, z)[c] = e.at(px, py, c);
            }
    return s;
}

// Trilinear and periodic from `s` to m^3 (texel centres at (i + 0.5) / n, as the GPU samples).
Solid upsample(const Solid& s, int m)
{
    Solid out{m, s.channels, std::vector<float>(static_cast<size_t>(m) * static_cast<size_t>(m) * static_cast<size_t>(m) * static_cast<size_t>(s.channels))};
    std::vector<int> lo(static_cast<size_t>(m));
    std::vector<float> f(static_cast<size_t>(m));
    for (int i = 0; i < m; ++i) {
        const double t = (i + 0.5) * s.n / m - 0.5, fl = std::floor(t);
        lo[static_cast<size_t>(i)] = static_cast<int>(fl), f[static_cast<size_t>(i)] = static_cast<float>(t - fl);
    }
    for (int z = 0; z < m; ++z)
        for (int y = 0; y < m; ++y)
            for (int x = 0; x < m; ++x) {
                float* o = out.at(x, y, z);
                for (int corner = 0; corner < 8; ++corner) {
                    const int dx = corner & 1, dy = (corner >> 1) & 1, dz = corner >> 2;
                    const float w = (dx ? f[static_cast<size_t>(x)] : 1 - f[static_cast<size_t>(x)]) * (dy ? f[static_cast<size_t>(y)] : 1 - f[static_cast<size_t>(y)]) *
                                    (dz ? f[static_cast<size_t>(z)] : 1 - f[static_cast<size_t>(z)]);
                    const float* in = s.at(wrapIndex(lo[static_cast<size_t>(x)] + dx, s.n), wrapIndex(lo[static_cast<size_t>(y)] + dy, s.n), wrapIndex(lo[static_cast<size_t>(z)] + dz, s.n));
                    for (int c = 0; c < s.channels; ++c) o[c] += w * in[c];
                }
            }
    return out;
}

// ---- One iteration

// The three slices through a voxel, as (u axis, v axis) of the exemplar: xy, xz, yz.
constexpr int kSliceAxes[3][2] = {{0, 1}, {0, 2}, {1, 2}};

// The N x N neighbourhood of voxel `p` in the slice spanned by axes (a, b), periodic, in the
// exemplar windows' order ((dv + r) * N + du + r) * channels + c.
void gatherSlice(const Solid& s, const int p[3], int a, int b, int kernel, float* out)
{
    const int r = kernel / 2;
    int q[3] = {p[0], p[1], p[2]};
    for (int dv = -r; dv <= r; ++dv) {
        q[b] = wrapIndex(p[b] + dv, s.n);
        for (int du = -r; du <= r; ++du) {
            q[a] = wrapIndex(p[a] + du, s.n);
            const float* v = s.at(q[0], q[1], q[2]);
            for (int c = 0; c < s.channels; ++c) *out++ = v[c];
        }
    }
}

// Runs plane(z) for every z in [0, n) on the workers; planes are taken by whichever worker is
// free, and as each plane's result depends on z alone, so does the sum (added in plane order).
// Progress advances by `perPlane` for each plane done.
template <class PlaneFn> double forPlanes(int n, int wanted, PlaneFn plane, Progress* progress, double perPlane)
{
    std::vector<double> sums(static_cast<size_t>(n), 0.0);
    const int workers = wanted > 0 ? wanted : static_cast<int>(std::max(1u, std::min(8u, std::thread::hardware_concurrency())));
    std::atomic<int> next{0}, done{0};
    int reported = 0;
    std::vector<std::thread> threads;
    for (int w = 0; w < workers; ++w)
        threads.emplace_back([&, w] {
            for (int z = next++; z < n; z = next++) {
                sums[static_cast<size_t>(z)] = plane(z);
                ++done;
                // Only the first worker draws, so Progress never runs on two threads at once.
                for (; w == 0 && progress && reported < done; ++reported) progress->advance(perPlane);
            }
        });
    for (auto& t : threads) t.join();
    for (; progress && reported < n; ++reported) progress->advance(perPlane);
    double sum = 0;
    for (double e : sums) sum += e;
    return sum;
}

// Each voxel's nearest observation for each of its three slices, and the squared distance.
struct Matches {
    std::vector<int> index[3];
    std::vector<float> distance[3];
};

struct Pass {
    const Observations& obs;
    const SynthesisParams& params;
    const Solid& from;
};

// Finds the matches of plane z; returns the plane's summed squared distances.
double searchPlane(const Pass& pass, int z, Matches& matches)
{
    const Observations& o = pass.obs;
    const Solid& s = pass.from;
    std::vector<float> window(static_cast<size_t>(o.D)), query(static_cast<size_t>(o.dims));
    double energy = 0;
    for (int y = 0; y < s.n; ++y)
        for (int x = 0; x < s.n; ++x) {
            const int p[3] = {x, y, z};
            const size_t voxel = (static_cast<size_t>(z) * static_cast<size_t>(s.n) + static_cast<size_t>(y)) * static_cast<size_t>(s.n) + static_cast<size_t>(x);
            if (o.dims > o.d) query[static_cast<size_t>(o.d)] = o.categoryScale * categoryAt(pass.params, x, s.n);
            for (int slice = 0; slice < 3; ++slice) {
                gatherSlice(s, p, kSliceAxes[slice][0], kSliceAxes[slice][1], o.kernel, window.data());
                project(o, window.data(), query.data());
                const Match m = nearest(o, query.data(), pass.params.probes);
                matches.index[slice][voxel] = m.index;
                matches.distance[slice][voxel] = m.distance;
                energy += m.distance;
            }
        }
    return energy;
}

// Kopf et al.'s robust weight for a match at squared distance d2: |d|^(r - 2) with r = 0.8, so
// that a few bad matches do not pull a voxel toward their average (which blurs).
float robustWeight(float d2) { return std::pow(d2 + 1e-4f, -0.6f); }

// The value the matches suggest for voxel p: with Update::Centre the mean of its own three
// matches' centre pixels (Program 10 as written); with Update::Patches the weighted mean, over
// the three slices and every N x N window in them that covers p, of the pixel each window's
// match has where p lies (Kwatra et al. 2005, Kopf et al. 2007).
void suggest(const Pass& pass, const Matches& matches, const int p[3], float* target)
{
    const Observations& o = pass.obs;
    const int n = pass.from.n, r = o.kernel / 2;
    const bool patches = pass.params.update == Update::Patches;
    float sum[4] = {0, 0, 0, 0}, weights = 0;
    for (int slice = 0; slice < 3; ++slice) {
        const int a = kSliceAxes[slice][0], b = kSliceAxes[slice][1];
        int q[3] = {p[0], p[1], p[2]};
        for (int dv = patches ? -r : 0; dv <= (patches ? r : 0); ++dv)
            for (int du = patches ? -r : 0; du <= (patches ? r : 0); ++du) {
                // The window centred at q = p - (du, dv) sees p at offset (du, dv).
                q[a] = wrapIndex(p[a] - du, n), q[b] = wrapIndex(p[b] - dv, n);
                const size_t voxel = (static_cast<size_t>(q[2]) * static_cast<size_t>(n) + static_cast<size_t>(q[1])) * static_cast<size_t>(n) + static_cast<size_t>(q[0]);
                const int j = matches.index[slice][voxel];
                const float w = patches ? robustWeight(matches.distance[slice][voxel]) : 1.0f;
                const float* pixel = o.windows.data() + static_cast<size_t>(j) * static_cast<size_t>(o.D) + static_cast<size_t>(((dv + r) * o.kernel + du + r) * o.channels);
                for (int c = 0; c < o.channels; ++c) sum[c] += w * pixel[c];
                weights += w;
            }
    }
    for (int c = 0; c < o.channels; ++c) target[c] = sum[c] / weights;
}

// Moves plane z of `to` toward what the matches suggest.
void updatePlane(const Pass& pass, const Matches& matches, int z, Solid& to)
{
    const Solid& s = pass.from;
    float target[4];
    for (int y = 0; y < s.n; ++y)
        for (int x = 0; x < s.n; ++x) {
            const int p[3] = {x, y, z};
            suggest(pass, matches, p, target);
            const float* old = s.at(x, y, z);
            float* out = to.at(x, y, z);
            for (int c = 0; c < s.channels; ++c) out[c] = old[c] + pass.params.step * (target[c] - old[c]);
        }
}

// One iteration: every voxel's matches from the previous state, then every voxel moved (so the
// order of planes and workers cannot matter). Returns the energy before the move.
double iterate(const Pass& pass, Solid& to, Progress& progress)
{
    const int n = pass.from.n;
    const size_t voxels = static_cast<size_t>(n) * static_cast<size_t>(n) * static_cast<size_t>(n);
    Matches matches;
    for (int slice = 0; slice < 3; ++slice) matches.index[slice].resize(voxels), matches.distance[slice].resize(voxels);
    const double energy = forPlanes(n, pass.params.threads, [&](int z) { return searchPlane(pass, z, matches); }, &progress, static_cast<double>(n) * n);
    forPlanes(n, pass.params.threads, [&](int z) { return updatePlane(pass, matches, z, to), 0.0; }, nullptr, 0.0);
    return energy / (3.0 * static_cast<double>(voxels));
}

// ---- Histogram matching

// Channel c's values of an exemplar, sorted: its quantile function.
std::vector<float> sortedChannel(const Exemplar& e, int c)
{
    std::vector<float> v;
    v.reserve(static_cast<size_t>(e.width) * static_cast<size_t>(e.height));
    for (int y = 0; y < e.height; ++y)
        for (int x = 0; x < e.width; ++x) v.push_back(e.at(x, y, c));
    std::sort(v.begin(), v.end());
    return v;
}

float quantile(const std::vector<float>& sorted, double f)
{
    const size_t i = std::min(sorted.size() - 1, static_cast<size_t>(f * static_cast<double>(sorted.size())));
    return sorted[i];
}

// `count` values whose histogram is the mixture (1 - c) A + c B, sorted.
std::vector<float> mixedTarget(const std::vector<std::vector<float>>& sorted, float c, size_t count)
{
    const size_t fromB = sorted.size() > 1 ? static_cast<size_t>(std::lround(c * static_cast<double>(count))) : 0, fromA = count - fromB;
    std::vector<float> target;
    target.reserve(count);
    for (size_t i = 0; i < fromA; ++i) target.push_back(quantile(sorted[0], (static_cast<double>(i) + 0.5) / static_cast<double>(fromA)));
    for (size_t i = 0; i < fromB; ++i) target.push_back(quantile(sorted[1], (static_cast<double>(i) + 0.5) / static_cast<double>(fromB)));
    std::sort(target.begin(), target.end());
    return target;
}

// Gives each channel of the solution the exemplar's histogram (for two exemplars, each x plane
// the mixture its category asks for), keeping the voxels' order: Kopf et al. (2007, Sec. 4.2)
// found that without it the averaging of overlapping matches washes the contrast out, and the
// washed-out solution then matches the exemplar's flattest windows (docs/appearance.md: brick at std 1.45/255).
void matchHistograms(Solid& s, const std::vector<Exemplar>& exemplars, const SynthesisParams& p)
{
    const int n = s.n;
    const bool perPlane = exemplars.size() > 1;
    const size_t group = perPlane ? static_cast<size_t>(n) * static_cast<size_t>(n) : static_cast<size_t>(n) * static_cast<size_t>(n) * static_cast<size_t>(n);
    for (int c = 0; c < s.channels; ++c) {
        std::vector<std::vector<float>> sorted;
        for (const Exemplar& e : exemplars) sorted.push_back(sortedChannel(e, c));
        for (int x = 0; x < (perPlane ? n : 1); ++x) {
            std::vector<std::pair<float, size_t>> order;  // (value, voxel): ties broken by the voxel
            order.reserve(group);
            for (int z = 0; z < n; ++z)
                for (int y = 0; y < n; ++y)
                    for (int xx = perPlane ? x : 0; xx < (perPlane ? x + 1 : n); ++xx)
                        order.emplace_back(s.at(xx, y, z)[c], (static_cast<size_t>(z) * static_cast<size_t>(n) + static_cast<size_t>(y)) * static_cast<size_t>(n) + static_cast<size_t>(xx));
            std::sort(order.begin(), order.end());
            const std::vector<float> target = mixedTarget(sorted, perPlane ? categoryAt(p, x, n) : 0.0f, group);
            for (size_t i = 0; i < group; ++i) s.v[order[i].second * static_cast<size_t>(s.channels) + static_cast<size_t>(c)] = target[i];
        }
    }
}

Texture3D toTexture(const Solid& s, Wrap wrap)
{
    Texture3D t = Texture3D::allocate(glm::ivec3(s.n), wrap);
    for (int z = 0; z < s.n; ++z)
        for (int y = 0; y < s.n; ++y)
            for (int x = 0; x < s.n; ++x) {
                const float* v = s.at(x, y, z);
                glm::vec4 texel(0.0f, 0.0f, 0.0f, 1.0f);
                for (int c = 0; c < 3; ++c) texel[c] = std::clamp(v[s.channels == 1 ? 0 : c], 0.0f, 1.0f);
                t.at(x, y, z) = texel;
            }
    return t;
}

}  // namespace

Exemplar shrinkExemplar(const Exemplar& e, int maxSide)
{
    const int side = std::max(e.width, e.height);
    if (side <= maxSide || maxSide <= 0) return e;
    const double f = static_cast<double>(maxSide) / side;
    return shrinkTo(e, std::max(1, static_cast<int>(std::lround(e.width * f))), std::max(1, static_cast<int>(std::lround(e.height * f))));
}

Exemplar toRgb(const Exemplar& e)
{
    if (e.channels == 3) return e;
    Exemplar out{e.width, e.height, 3, {}};
    out.values.reserve(e.values.size() * 3);
    for (float v : e.values) out.values.insert(out.values.end(), {v, v, v});
    return out;
}

void checkSynthesisParams(const SynthesisParams& p)
{
    const auto refuse = [](const std::string& what) { throw std::invalid_argument("texture synthesis: " + what); };
    if (p.kernel < 1 || p.kernel % 2 == 0) refuse("the kernel must be odd and positive, not " + std::to_string(p.kernel));
    if (p.size < 1 || p.levels < 1 || p.iterations < 0) refuse("size and levels must be positive and iterations not negative");
    if (p.components < 1 || p.clusters < 1 || p.probes < 1) refuse("components, clusters and probes must be positive");
    if (!(p.step > 0.0f && p.step <= 1.0f)) refuse("the step must lie in (0, 1]");
    const int coarsest = levelSize(p.size, p.levels, 0);
    if (coarsest < p.kernel)
        refuse("with " + std::to_string(p.levels) + " levels the coarsest solution is " + std::to_string(coarsest) + " texels, smaller than the kernel (" +
               std::to_string(p.kernel) + "); use fewer levels or a larger size");
}

void checkExemplar(const Exemplar& e, const SynthesisParams& p)
{
    const auto size = [](int w, int h) { return std::to_string(w) + " x " + std::to_string(h) + " px"; };
    if (e.channels != 1 && e.channels != 3) throw std::invalid_argument("an exemplar must be grey or RGB");
    if (e.values.size() != static_cast<size_t>(e.width) * static_cast<size_t>(e.height) * static_cast<size_t>(e.channels))
        throw std::invalid_argument("an exemplar's values do not match its size");
    const std::string kernel = std::to_string(p.kernel) + " x " + std::to_string(p.kernel);
    if (e.width < p.kernel || e.height < p.kernel)
        throw std::invalid_argument("the exemplar is " + size(e.width, e.height) + ", smaller than the kernel (" + kernel + ")");
    const int w = levelSize(e.width, p.levels, 0), h = levelSize(e.height, p.levels, 0);
    if (w < p.kernel || h < p.kernel)
        throw std::invalid_argument("the exemplar is " + size(e.width, e.height) + "; at the coarsest of " + std::to_string(p.levels) + " levels it is " +
                                    size(w, h) + ", smaller than the kernel (" + kernel + "); use fewer levels or a larger exemplar");
}

SynthesisResult synthesize(const std::vector<Exemplar>& exemplars, const SynthesisParams& p)
{
    checkSynthesisParams(p);
    if (exemplars.empty() || exemplars.size() > 2) throw std::invalid_argument("texture synthesis takes one or two exemplars");
    for (const Exemplar& e : exemplars) checkExemplar(e, p);
    if (exemplars.size() == 2 && exemplars[0].channels != exemplars[1].channels)
        throw std::invalid_argument("the two exemplars must have the same channels (see toRgb)");
    double total = 0;
    for (int l = 0; l < p.levels; ++l) total += std::pow(static_cast<double>(levelSize(p.size, p.levels, l)), 3) * p.iterations;
    Progress progress(p.label, total);
    SynthesisResult result;
    Solid solid;
    for (int level = 0; level < p.levels; ++level) {
        std::vector<Exemplar> pyramid;
        for (const Exemplar& e : exemplars) pyramid.push_back(exemplarLevel(e, p.levels, level));
        const Observations obs = buildObservations(pyramid, p);
        const int n = levelSize(p.size, p.levels, level);
        solid = level == 0 ? initialSolid(pyramid, p, n) : upsample(solid, n);
        // Matched from the start, so that every state the energy measures has the same histogram.
        if (p.histogram == Histogram::Match && level > 0) matchHistograms(solid, pyramid, p);
        Solid next = solid;
        result.energy.emplace_back();
        for (int i = 0; i < p.iterations; ++i) {
            result.energy.back().push_back(iterate({obs, p, solid}, next, progress));
            if (p.histogram == Histogram::Match) matchHistograms(next, pyramid, p);
            std::swap(solid, next);
        }
    }
    result.texture = toTexture(solid, p.wrap);
    return result;
}

}  // namespace mgr
