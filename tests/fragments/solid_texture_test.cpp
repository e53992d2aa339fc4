#include <doctest/doctest.h>

#include <cmath>

#include "runtime/glsl/program_builder.h"
#include "runtime/model/texture.h"
#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {
// A texture of 8^3 texels whose red is a hash of the texel (so every wrap shows), green its p.
std::shared_ptr<Texture3D> hashed(Wrap wrap)
{
    auto t = std::make_shared<Texture3D>(Texture3D::allocate({8, 8, 8}, wrap));
    for (int z = 0; z < 8; ++z)
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 8; ++x)
                t->at(x, y, z) = {static_cast<float>(((x * 7 + y * 13 + z * 29) % 17)) / 16.0f, (x + 0.5f) / 8.0f, 0.5f, 1.0f};
    return t;
}

glm::vec4 texelAt(const std::shared_ptr<Texture3D>& t, const glm::vec3& position, const Json& transform)
{
    ProbeCase c;
    c.inputs["color"] = glm::vec4(0.1f, 0.2f, 0.3f, 0.7f);
    c.inputs["solid"] = t;
    c.position = position;
    return runFragment("solid_texture", {{"transform", transform}}, c, "texel");
}

std::string fragmentFile(const std::string& name) { return (shaderDir() / "fragments" / (name + ".glsl")).string(); }

// An inline fragment giving every sample the same opaque grey.
const std::string kFlat = "  flat: {type: shader.fragment, source: \"/*--- mgr-fragment\\nname: flat\\nstage: classify\\noutputs:\\n"
                          "  color: {type: vec4}\\n---*/\\nvoid mgr_flat(out vec4 color) { color = vec4(0.5, 0.5, 0.5, 1.0); }\\n\"}\n";

// Sign changes of (value - row mean) along each row of a frame's red channel, summed.
int crossings(const Frame& f)
{
    int n = 0;
    for (int y = 0; y < f.size.y; ++y) {
        double mean = 0;
        for (int x = 0; x < f.size.x; ++x) mean += f.rgba[4 * static_cast<size_t>(y * f.size.x + x)];
        mean /= f.size.x;
        for (int x = 1; x < f.size.x; ++x) {
            const double a = f.rgba[4 * static_cast<size_t>(y * f.size.x + x - 1)] - mean;
            const double b = f.rgba[4 * static_cast<size_t>(y * f.size.x + x)] - mean;
            n += (a < 0) != (b < 0);
        }
    }
    return n;
}
}  // namespace

TEST_CASE("fragments/solid_texture: texture coordinates are the transform of the world position, wrapped as the texture says")
{
    const Json scale = {{"scale", 0.1}};  // a 10 mm period
    for (Wrap wrap : {Wrap::Repeat, Wrap::Mirror, Wrap::Clamp}) {
        CAPTURE(wrapName(wrap));
        const auto t = hashed(wrap);
        // Inside one period and outside it, on and off texel centres: the GPU's trilinear
        // fetch with the texture's wrap mode agrees with the CPU's (half floats: 1e-3).
        for (const glm::vec3 x : {glm::vec3(3.1f, 4.7f, 5.5f), glm::vec3(13.1f, -4.7f, 25.5f), glm::vec3(-7.3f, 18.2f, 9.9f)}) {
            CAPTURE(x.x);
            const glm::vec4 gpu = texelAt(t, x, scale), cpu = t->sample(x * 0.1f);
            CHECK(gpu.r == doctest::Approx(cpu.r).epsilon(2e-3));
            CHECK(gpu.g == doctest::Approx(cpu.g).epsilon(2e-3));
        }
    }
    // Repeat: one period on, the same texel; mirror: the next period is the reflection.
    const glm::vec3 x(3.1f, 4.7f, 5.5f);
    CHECK(texelAt(hashed(Wrap::Repeat), x + glm::vec3(10, 0, 0), scale).r == doctest::Approx(texelAt(hashed(Wrap::Repeat), x, scale).r).epsilon(1e-3));
    CHECK(texelAt(hashed(Wrap::Mirror), glm::vec3(20.0f - x.x, x.y, x.z), scale).r == doctest::Approx(texelAt(hashed(Wrap::Mirror), x, scale).r).epsilon(1e-3));
    // A similarity: rotated 90 degrees about z, p follows the world's y.
    const Json turned = {{"scale", 0.1}, {"rotate", {0, 0, 90}}, {"translate", {0.5, 0, 0}}};
    for (float y : {2.5f, 7.5f, 31.0f}) {
        CAPTURE(y);
        const float p = 0.5f - 0.1f * y;  // x -> (-y, x, z) after the scale, then the offset
        CHECK(texelAt(hashed(Wrap::Repeat), {0, y, 0}, turned).g == doctest::Approx(hashed(Wrap::Repeat)->sample({p, 0, 0}).g).epsilon(2e-3));
    }
}

TEST_CASE("fragments/solid_texture: doubling the scale halves the features (the seed's Fig. 70, 30 against 15)")
{
    auto view = [&](double scale) {
        const std::string s = std::to_string(scale);
        auto f = loadYaml("mgr: 1\nnodes:\n"
                          "  ct: {type: image.phantom, kind: ellipsoid, size: [64, 64, 16], spacing: [1, 1, 1], ellipsoid: {radii: [30, 30, 6]}}\n"
                          "  noise: {type: texture.procedural, kind: noise, cells: 4, octaves: 1}\n"
                          + kFlat +
                          "  tex: {type: shader.fragment, file: " + fragmentFile("solid_texture") + ", inputs: {color: flat.color, solid: noise},"
                          " params: {transform: {scale: " + s + "}}}\n"
                          "  view: {type: compositor.slice_view, volume: ct.intensity, orientation: axial, color: tex.textured}\n");
        FrameRequest r;
        r.size = {128, 128};
        return crossings(renderView(*f, "view", r));
    };
    const int at15 = view(0.015), at30 = view(0.03);
    CAPTURE(at15);
    CAPTURE(at30);
    CHECK(at15 > 100);
    const double ratio = static_cast<double>(at30) / at15;
    CHECK(ratio > 1.6);
    CHECK(ratio < 2.4);
}

TEST_CASE("fragments/solid_texture: a transform that is not a similarity or a 4 x 4 matrix is an error at its line")
{
    const std::string scene = "mgr: 1\nnodes:\n  noise: {type: texture.procedural}\n" + kFlat +
                              "  tex:\n    type: shader.fragment\n    file: " + fragmentFile("solid_texture") + "\n"
                              "    inputs: {color: flat.color, solid: noise}\n    params:\n      transform: {scale: 0.1, shear: 2}\n";
    const SceneError e = expectSceneError(scene);
    CHECK(e.nodeId() == "tex");
    CHECK(e.line() == 10);
    const SceneError m = expectSceneError("mgr: 1\nnodes:\n  noise: {type: texture.procedural}\n" + kFlat +
                                          "  tex:\n    type: shader.fragment\n    file: " + fragmentFile("solid_texture") + "\n"
                                          "    inputs: {color: flat.color, solid: noise}\n    params:\n      transform: {matrix: [[1, 0, 0], [0, 1, 0]]}\n");
    CHECK(m.line() == 10);
}
