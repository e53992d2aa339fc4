#include <doctest/doctest.h>

#include <cmath>
#include <functional>

#include "runtime/io/image2d_io.h"
#include "runtime/model/synthesis.h"
#include "runtime/model/texture.h"
#include "tests/support/harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {
// A checker of 4-pixel squares (period 8), 0.2 and 0.8: the one 2D texture whose 3D version
// (c(x) xor c(y) xor c(z)) has every axis-aligned slice exactly like it.
float checker(int x, int y) { return ((x / 4) + (y / 4)) % 2 ? 0.8f : 0.2f; }

// Noise in [lo, lo + 0.2]: a plain texture of a known mean.
std::function<float(int, int)> noise(float lo)
{
    return [lo](int x, int y) { return lo + 0.2f * static_cast<float>((x * 7919 + y * 104729) % 97) / 96.0f; };
}

Exemplar exemplarOf(int w, int h, const std::function<float(int, int)>& value)
{
    Exemplar e{w, h, 1, {}};
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) e.values.push_back(value(x, y));
    return e;
}

void writePng(const std::filesystem::path& file, int w, int h, const std::function<float(int, int)>& value)
{
    std::vector<unsigned char> pixels;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) pixels.push_back(static_cast<unsigned char>(std::lround(255.0f * value(x, y))));
    writePixels(file, w, h, 1, ScalarType::U8, ScalarType::U8, pixels.data());
}

// Mean over the volume of (r(x) - mean)(r(x + lag along `axis`) - mean), periodic.
double autocorrelation(const Texture3D& t, int axis, int lag)
{
    double mean = 0;
    for (const auto& v : t.texels) mean += v.r;
    mean /= static_cast<double>(t.texels.size());
    double sum = 0;
    const glm::ivec3 n = t.size;
    for (int z = 0; z < n.z; ++z)
        for (int y = 0; y < n.y; ++y)
            for (int x = 0; x < n.x; ++x) {
                glm::ivec3 b(x, y, z);
                b[axis] = (b[axis] + lag) % n[axis];
                sum += (t.at(x, y, z).r - mean) * (t.at(b.x, b.y, b.z).r - mean);
            }
    return sum / static_cast<double>(t.texels.size());
}

// Mean red of the planes x in [x0, x1).
double meanOfPlanes(const Texture3D& t, int x0, int x1)
{
    double sum = 0;
    int count = 0;
    for (int z = 0; z < t.size.z; ++z)
        for (int y = 0; y < t.size.y; ++y)
            for (int x = x0; x < x1; ++x) sum += t.at(x, y, z).r, ++count;
    return sum / count;
}

SynthesisParams small()
{
    SynthesisParams p;
    p.size = 32;
    p.levels = 2;
    p.iterations = 4;
    return p;
}
}  // namespace

TEST_CASE("nodes/texture.synthesis: the energy falls within every level, and from the noise to the end by more than 2")
{
    const SynthesisResult r = synthesize({exemplarOf(32, 32, checker)}, small());
    REQUIRE(r.energy.size() == 2);
    for (const auto& level : r.energy) {
        REQUIRE(level.size() == 4);
        CHECK(level.back() < level.front());
    }
    CHECK(r.energy.back().back() < 0.5 * r.energy.front().front());
}

TEST_CASE("nodes/texture.synthesis: a checker of period 8 gives slices of period 8 and the exemplar's histogram")
{
    const SynthesisResult r = synthesize({exemplarOf(32, 32, checker)}, small());
    const Texture3D& t = r.texture;
    REQUIRE(t.size == glm::ivec3(32));
    CHECK(t.wrap == Wrap::Repeat);
    for (int axis = 0; axis < 3; ++axis) {
        CAPTURE(axis);
        // Anticorrelated half a period away, correlated a period away, along every axis.
        CHECK(autocorrelation(t, axis, 4) < -0.02);
        CHECK(autocorrelation(t, axis, 8) > 0.02);
    }
    int dark = 0;
    for (const auto& v : t.texels) {
        CHECK(v.a == 1.0f);
        dark += v.r < 0.5f;
    }
    CHECK(dark == doctest::Approx(0.5 * 32 * 32 * 32).epsilon(0.02));  // half dark, as the exemplar
}

TEST_CASE("nodes/texture.synthesis: with two exemplars the p = 0 end looks like the first and the p = 1 end like the second")
{
    TempDir dir;
    writePng(dir / "dark.png", 32, 32, noise(0.1f));
    writePng(dir / "bright.png", 32, 32, noise(0.7f));
    writeText(dir / "s.yaml", "mgr: 1\nnodes:\n  t: {type: texture.synthesis, exemplar: dark.png, exemplar2: bright.png, size: 32, levels: 2, iterations: 2}\n");
    const auto t = loadFile(dir / "s.yaml")->evaluateAs<Texture3D>("t");
    REQUIRE(t->size == glm::ivec3(32));
    CHECK(meanOfPlanes(*t, 0, 6) == doctest::Approx(0.2).epsilon(0.15));
    CHECK(meanOfPlanes(*t, 26, 32) == doctest::Approx(0.8).epsilon(0.05));
    CHECK(meanOfPlanes(*t, 14, 18) > 0.3);  // between them, a mixture
    CHECK(meanOfPlanes(*t, 14, 18) < 0.7);
}

TEST_CASE("nodes/texture.synthesis: a seed gives the same texture every time, another seed another one")
{
    TempDir dir;
    writePng(dir / "checker.png", 32, 32, checker);
    auto make = [&](int seed) {
        writeText(dir / "s.yaml", "mgr: 1\nnodes:\n  t: {type: texture.synthesis, exemplar: checker.png, size: 16, levels: 1, iterations: 2, seed: " +
                                      std::to_string(seed) + "}\n");
        return loadFile(dir / "s.yaml")->evaluateAs<Texture3D>("t");
    };
    const auto a = make(7), b = make(7), c = make(8);
    CHECK(a->texels == b->texels);
    CHECK(a->texels != c->texels);
}

TEST_CASE("nodes/texture.synthesis: an exemplar smaller than the kernel, or not an image, or missing, is an error naming it at its line")
{
    TempDir dir;
    writePng(dir / "tiny.png", 4, 4, checker);
    writeText(dir / "fake.png", "this is not a PNG\n");
    for (const char* name : {"tiny.png", "fake.png", "missing.png"}) {
        CAPTURE(name);
        writeText(dir / "s.yaml", std::string("mgr: 1\nnodes:\n  t:\n    type: texture.synthesis\n    size: 32\n    exemplar: ") + name + "\n");
        const SceneError e = expectSceneErrorInFile(dir / "s.yaml");
        CHECK(e.nodeId() == "t");
        CHECK(e.line() == 6);
        CHECK(e.message().find(name) != std::string::npos);
    }
    // Levels that leave the coarsest solution smaller than the kernel.
    writePng(dir / "checker.png", 32, 32, checker);
    writeText(dir / "s.yaml", "mgr: 1\nnodes:\n  t:\n    type: texture.synthesis\n    exemplar: checker.png\n    size: 16\n    levels: 3\n");
    const SceneError l = expectSceneErrorInFile(dir / "s.yaml");
    CHECK(l.line() == 7);
    CHECK(l.message().find("kernel") != std::string::npos);
}
