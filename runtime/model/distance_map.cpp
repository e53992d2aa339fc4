#include "runtime/model/distance_map.h"

#include <cmath>
#include <cstddef>
#include <limits>

namespace mgr {
namespace {

constexpr float kFar = std::numeric_limits<float>::infinity();

// Scratch for one line: the parabolas of the lower envelope and where each begins.
struct Envelope {
    std::vector<float> line;
    std::vector<int> site;
    std::vector<double> start;
};

// Where the parabolas w2 (x - q)^2 + f(q) and w2 (x - r)^2 + f(r) cross (q > r).
double crossing(const std::vector<float>& f, int q, int r, double w2)
{
    return ((f[q] + w2 * q * q) - (f[r] + w2 * r * r)) / (2.0 * w2 * (q - r));
}

// One line of n values at `values`, `stride` apart: value(p) = min over q of w2 (p - q)^2 + value(q).
void transformLine(float* values, int n, std::ptrdiff_t stride, double w2, Envelope& e)
{
    e.line.resize(static_cast<std::size_t>(n));
    e.site.resize(static_cast<std::size_t>(n));
    e.start.resize(static_cast<std::size_t>(n) + 1);
    int k = -1;
    for (int q = 0; q < n; ++q) {
        e.line[q] = values[q * stride];
        if (e.line[q] == kFar) continue;
        double s = -std::numeric_limits<double>::infinity();
        while (k >= 0 && (s = crossing(e.line, q, e.site[k], w2)) <= e.start[k]) --k;
        if (k < 0) s = -std::numeric_limits<double>::infinity();
        e.site[++k] = q;
        e.start[k] = s;
    }
    if (k < 0) return;  // no finite value on this line: it stays far
    e.start[k + 1] = std::numeric_limits<double>::infinity();
    for (int p = 0, j = 0; p < n; ++p) {
        while (e.start[j + 1] < p) ++j;
        const double d = p - e.site[j];
        values[p * stride] = static_cast<float>(w2 * d * d + e.line[e.site[j]]);
    }
}

}  // namespace

std::vector<float> squaredDistanceMap(std::span<const std::uint8_t> mask, glm::ivec3 size, glm::dvec3 step,
                                      std::uint8_t target)
{
    std::vector<float> d(mask.size());
    for (std::size_t i = 0; i < mask.size(); ++i) d[i] = mask[i] == target ? 0.0f : kFar;
    const std::ptrdiff_t sx = 1, sy = size.x, sz = static_cast<std::ptrdiff_t>(size.x) * size.y;
    Envelope e;
    for (int k = 0; k < size.z; ++k)
        for (int j = 0; j < size.y; ++j) transformLine(&d[static_cast<std::size_t>(k * sz + j * sy)], size.x, sx, step.x * step.x, e);
    for (int k = 0; k < size.z; ++k)
        for (int i = 0; i < size.x; ++i) transformLine(&d[static_cast<std::size_t>(k * sz + i)], size.y, sy, step.y * step.y, e);
    for (int j = 0; j < size.y; ++j)
        for (int i = 0; i < size.x; ++i) transformLine(&d[static_cast<std::size_t>(j * sy + i)], size.z, sz, step.z * step.z, e);
    return d;
}

}  // namespace mgr
