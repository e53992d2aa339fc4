// texture.procedural: tileable solid textures from formulas (noise, fibres, bands, blobs,
// strokes), the library the seed lacked. Every pattern is periodic with period 1 in (p, q, s).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "runtime/engine/node_context.h"
#include "runtime/model/texture.h"

namespace mgr {
namespace {

constexpr double kTwoPi = 6.283185307179586;

std::uint32_t hash(std::uint32_t x)
{
    x ^= x >> 16;
    x *= 0x7feb352dU;
    x ^= x >> 15;
    x *= 0x846ca68bU;
    x ^= x >> 16;
    return x;
}

double unitOf(std::uint32_t h) { return static_cast<double>(h) / 4294967295.0; }

// Lattice point c of a lattice that repeats every `period` cells along each axis, hashed with the seed.
std::uint32_t latticeHash(glm::ivec3 c, glm::ivec3 period, std::uint32_t seed)
{
    auto wrap = [](int a, int n) { return static_cast<std::uint32_t>(((a % n) + n) % n); };
    return hash(wrap(c.x, period.x) + 1619U * hash(wrap(c.y, period.y) + 31337U * hash(wrap(c.z, period.z) + 6971U * hash(seed))));
}

glm::dvec3 unitVector(std::uint32_t h)
{
    const double z = 2.0 * unitOf(hash(h)) - 1.0, a = kTwoPi * unitOf(hash(h ^ 0x9e3779b9U));
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    return {r * std::cos(a), r * std::sin(a), z};
}

double fade(double t) { return t * t * t * (t * (t * 6 - 15) + 10); }
double lerp(double a, double b, double t) { return a + t * (b - a); }

// Perlin gradient noise at x (lattice units) on a lattice repeating every `period` cells: [-1, 1].
double gradientNoise(const glm::dvec3& x, glm::ivec3 period, std::uint32_t seed)
{
    const glm::dvec3 f = glm::floor(x), d = x - f;
    const glm::ivec3 c(f);
    double corner[8];
    for (int n = 0; n < 8; ++n) {
        const glm::ivec3 o(n & 1, (n >> 1) & 1, (n >> 2) & 1);
        corner[n] = glm::dot(unitVector(latticeHash(c + o, period, seed)), d - glm::dvec3(o));
    }
    const glm::dvec3 w(fade(d.x), fade(d.y), fade(d.z));
    const double y0 = lerp(lerp(corner[0], corner[1], w.x), lerp(corner[2], corner[3], w.x), w.y);
    const double y1 = lerp(lerp(corner[4], corner[5], w.x), lerp(corner[6], corner[7], w.x), w.y);
    return std::clamp(1.5 * lerp(y0, y1, w.z), -1.0, 1.0);
}

// Fractal noise over one period with `cells` lattice cells along each axis: [-1, 1].
double fractalNoise(const glm::dvec3& pqs, glm::ivec3 cells, int octaves, std::uint32_t seed)
{
    double sum = 0.0, amplitude = 1.0, total = 0.0;
    for (int o = 0; o < octaves; ++o) {
        const glm::ivec3 n = cells * (1 << o);
        sum += amplitude * gradientNoise(pqs * glm::dvec3(n), n, seed + 1013U * static_cast<std::uint32_t>(o));
        total += amplitude;
        amplitude *= 0.5;
    }
    return sum / total;
}

// Cellular noise: the distances (lattice units) to the nearest and second-nearest of one
// jittered feature point per cell, on a lattice of `cells` repeating cells.
glm::dvec2 cellular(const glm::dvec3& pqs, int cells, std::uint32_t seed)
{
    const glm::dvec3 x = pqs * static_cast<double>(cells);
    const glm::ivec3 c(glm::floor(x));
    double f1 = std::numeric_limits<double>::max(), f2 = f1;
    for (int k = -1; k <= 1; ++k)
        for (int j = -1; j <= 1; ++j)
            for (int i = -1; i <= 1; ++i) {
                const glm::ivec3 cell = c + glm::ivec3(i, j, k);
                const std::uint32_t h = latticeHash(cell, glm::ivec3(cells), seed);
                const glm::dvec3 point = glm::dvec3(cell) + glm::dvec3(unitOf(h), unitOf(hash(h + 1U)), unitOf(hash(h + 2U)));
                const double d = glm::length(point - x);
                if (d < f1) f2 = f1, f1 = d;
                else if (d < f2) f2 = d;
            }
    return {f1, f2};
}

struct Pattern {
    std::string kind;
    int cells = 4;
    int octaves = 3;
    std::uint32_t seed = 1;
};

// The pattern in [0, 1] at texture coordinates pqs in [0, 1)^3.
double pattern(const Pattern& p, const glm::dvec3& pqs)
{
    const int n = p.cells;
    if (p.kind == "noise") return 0.5 + 0.5 * fractalNoise(pqs, glm::ivec3(n), p.octaves, p.seed);
    if (p.kind == "fibres") {
        // Eight times finer across p than along it: streaks along p.
        const double f = fractalNoise(pqs, glm::ivec3(std::max(1, n / 4), 2 * n, 2 * n), p.octaves, p.seed);
        return std::clamp(0.5 + 0.9 * f, 0.0, 1.0);
    }
    if (p.kind == "bands") {
        // Rings of constant t = 2 |s - 0.5|, `cells` bands from the medial locus to the boundary,
        // their edges bent by noise of (p, q, t): the same on the top side and the bottom.
        const double t = 2.0 * std::abs(pqs.z - 0.5);
        const double bend = 0.05 * fractalNoise({pqs.x, pqs.y, t}, glm::ivec3(std::max(1, n / 2)), p.octaves, p.seed);
        return 0.5 + 0.5 * std::cos(kTwoPi * n * (t + bend));
    }
    if (p.kind == "blobs") {
        // Lobules: bright inside a cell, dark on thin septa where two cells meet.
        const glm::dvec2 f = cellular(pqs, n, p.seed);
        return std::clamp((f.y - f.x) / 0.25, 0.0, 1.0);
    }
    // strokes: dark lines along p, `cells` rows across q and s, each broken into dashes by 1D noise along p.
    const glm::dvec2 across = glm::dvec2(pqs.y, pqs.z) * static_cast<double>(2 * n);
    const glm::ivec2 row(glm::floor(across));
    const std::uint32_t h = latticeHash({0, row.x, row.y}, glm::ivec3(1, 2 * n, 2 * n), p.seed);
    const glm::dvec2 centre = glm::dvec2(row) + glm::dvec2(0.3 + 0.4 * unitOf(h), 0.3 + 0.4 * unitOf(hash(h)));
    const double d = glm::length(across - centre);
    const double dash = gradientNoise({pqs.x * 4.0 * n, 0.5 + row.x, 0.5 + row.y}, glm::ivec3(4 * n, 2 * n, 2 * n), p.seed + 77U);
    const double ink = std::exp(-(d * d) / (2.0 * 0.08 * 0.08)) * (dash > -0.1 ? 1.0 : 0.0);
    return 1.0 - ink;
}

glm::vec4 colorOf(const Json& colors, int which)
{
    const Json& c = colors[static_cast<size_t>(which)];
    return {c[0].get<float>(), c[1].get<float>(), c[2].get<float>(), c[3].get<float>()};
}

Outputs evaluate(NodeContext& c)
{
    const int size = c.integer("size");
    const Pattern p{c.text("kind"), c.integer("cells"), c.integer("octaves"), static_cast<std::uint32_t>(c.param("seed").get<std::uint64_t>())};
    const glm::vec4 low = colorOf(c.param("colors"), 0), high = colorOf(c.param("colors"), 1);
    auto t = std::make_shared<Texture3D>(Texture3D::allocate(glm::ivec3(size), *wrapFromName(c.text("wrap"))));
    for (int z = 0; z < size; ++z)
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                const glm::dvec3 pqs = (glm::dvec3(x, y, z) + 0.5) / static_cast<double>(size);  // texel centres
                t->at(x, y, z) = glm::mix(low, high, static_cast<float>(pattern(p, pqs)));
            }
    return {{"texture", t}};
}

const NodeRegistration registration{NodeTypeDef{
    .name = "texture.procedural",
    .doc = "A tileable solid texture from a formula: noise, fibres along p, bands in t, blobs, strokes along p.",
    .inputs = {},
    .outputs = {{"texture", Texture3D::kType, "RGBA texels, one period in texture coordinates [0, 1]^3"}},
    .fileParams = {},
    .cache = CachePolicy::Disk,
    .check = {},
    .evaluate = evaluate,
}};

}  // namespace
}  // namespace mgr
