#include <doctest/doctest.h>

#include <cmath>

#include "runtime/glsl/program_builder.h"
#include "runtime/model/texture.h"
#include "tests/fragments/textures.h"
#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {
glm::vec3 bumped(const std::shared_ptr<Texture3D>& t, glm::vec3 position, glm::vec3 normal, double strength)
{
    ProbeCase c;
    c.inputs["solid"] = t;
    c.position = position;
    c.normal = normal;
    return glm::vec3(runFragment("surface_bump", {{"transform", {{"scale", 0.1}}}, {"strength", strength}}, c));
}

std::string fragmentFile(const std::string& name) { return (shaderDir() / "fragments" / (name + ".glsl")).string(); }
}  // namespace

TEST_CASE("fragments/surface_bump: strength 0 or a constant texture keeps the normal, and a wave tips it the bump fragment's way")
{
    const auto flat = flatTexture({0.4f, 0.4f, 0.4f, 1.0f});
    for (const glm::vec3 n : {glm::vec3(0, 0, -1), glm::normalize(glm::vec3(0.3f, -0.8f, 0.2f))}) {
        for (const glm::vec3 x : {glm::vec3(1.3f, 2.9f, -4.0f), glm::vec3(-6.0f, 3.5f, 8.0f)}) {
            for (const glm::vec3 b : {bumped(waveTexture(), x, n, 0.0), bumped(flat, x, n, 30.0)})
                for (int i = 0; i < 3; ++i) CHECK(b[i] == doctest::Approx(n[i]).epsilon(1e-5).scale(1.0));
            const glm::vec3 tipped = bumped(waveTexture(), x, n, 6.0);
            CHECK(glm::length(tipped) == doctest::Approx(1.0f).epsilon(1e-4));
            CHECK(glm::length(tipped - n) > 0.02f);
        }
    }
    // Facing -z at the origin, the height rises along +x: the normal tips toward -x.
    CHECK(bumped(waveTexture(), {0, 0, 0}, {0, 0, -1}, 6.0).x < -0.1f);
}

TEST_CASE("fragments/surface_bump: a bumped sphere's surface changes where it is drawn and nowhere else")
{
    auto scene = [](const std::string& strength) {
        return "mgr: 1\nnodes:\n"
               "  p: {type: image.phantom, kind: ellipsoid, size: [40, 40, 40], spacing: [1, 1, 1], ellipsoid: {radii: [14, 14, 14], value: 1000}}\n"
               "  ball: {type: shape.mesh, labels: p.labels}\n"
               "  bumps: {type: texture.procedural, kind: noise, cells: 4, size: 32}\n"
               "  col: {type: shader.fragment, file: " + fragmentFile("surface_color") + ", params: {rgba: [0.8, 0.7, 0.6, 1]}}\n"
               "  b: {type: shader.fragment, file: " + fragmentFile("surface_bump") + ", inputs: {solid: bumps}, params: {strength: " + strength + ", transform: {scale: 0.06}}}\n"
               "  lit: {type: shader.fragment, file: " + fragmentFile("surface_phong") + ", inputs: {color: col.color, normal: b.bumped}, params: {specular: 0}}\n"
               "  s: {type: shader.surface, mesh: ball, color: lit.shaded}\n"
               "  view: {type: compositor.surface, surfaces: [s]}\n";
    };
    const FrameRequest r = headOn();
    auto plain = loadYaml(scene("0"));
    auto rough = loadYaml(scene("8"));
    const Frame a = renderView(*plain, "view", r), b = renderView(*rough, "view", r);
    int drawn = 0, changed = 0, changedOutside = 0;
    for (size_t i = 0; i < a.rgba.size(); i += 4) {
        const bool on = a.rgba[i] > 0.02f;
        drawn += on;
        if (std::abs(a.rgba[i] - b.rgba[i]) > 0.03f) (on ? changed : changedOutside)++;
    }
    CAPTURE(drawn);
    CAPTURE(changed);
    CHECK(drawn > 300);
    CHECK(changed > drawn / 4);
    CHECK(changedOutside == 0);
}
