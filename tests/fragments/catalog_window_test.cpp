#include <doctest/doctest.h>

#include <cmath>

#include <glm/glm.hpp>

#include "runtime/glsl/program_builder.h"
#include "runtime/model/catalog.h"
#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {
// The project's bent tube phantom, fitted and catalogued.
const std::string kScene =
    "mgr: 1\nnodes:\n"
    "  arc: {type: image.phantom, kind: tube}\n"
    "  tube: {type: shape.medial, fit: {labels: arc.labels, kind: tube, grid: [14, 1], spokes: 16}}\n"
    "  cat: {type: catalog.scene, shapes: [tube], reference: arc.labels}\n";

bool inside(float x, glm::vec2 range, float margin) { return x > range.x + margin && x < range.y - margin; }
bool outside(float x, glm::vec2 range, float margin) { return x < range.x - margin || x > range.y + margin; }
}  // namespace

TEST_CASE("fragments/catalog_window: exactly the (u, v) range of the object goes, as the CPU catalog places it")
{
    auto f = loadYaml(kScene);
    const auto catalog = f->evaluateAs<Catalog>("cat");
    const auto labels = f->evaluateAs<Labels>("arc.labels");
    const glm::vec2 u{0.3f, 0.6f}, v{0.5f, 0.7f};
    const Json params = {{"object", 1}, {"u", {u.x, u.y}}, {"v", {v.x, v.y}}, {"t", {0.0, 1.0}}};
    // Points of the tube well inside the window and well outside it, by the CPU catalog.
    std::vector<glm::dvec3> in, out;
    const Geometry& g = labels->geometry;
    const float margin = 0.03f;  // interpolation near the window's edges
    for (int k = 0; k < g.size.z; ++k)
        for (int j = 0; j < g.size.y; ++j)
            for (int i = 0; i < g.size.x; ++i) {
                const glm::dvec3 x = g.indexToWorld({i, j, k});
                const Catalog::Sample s = catalog->at(x);
                if (s.object != 1 || s.t > 0.9f) continue;  // inside the tube, away from its skin
                if (inside(s.u, u, margin) && inside(s.v, v, margin)) in.push_back(x);
                else if (outside(s.u, u, margin) || outside(s.v, v, margin)) out.push_back(x);
            }
    REQUIRE(in.size() >= 10);
    REQUIRE(out.size() >= 10);
    auto alpha = [&](const glm::dvec3& x) {
        ProbeCase c;
        c.inputs["color"] = glm::vec4(0.2f, 0.4f, 0.6f, 0.8f);
        c.inputs["x2u"] = f->evaluate("cat.x2u");
        c.position = glm::vec3(x);
        return runFragment("catalog_window", params, c).a;
    };
    // About 40 of each on the GPU: all of the first go, none of the second.
    auto every = [](const std::vector<glm::dvec3>& v) { return std::max<size_t>(1, v.size() / 40); };
    for (size_t n = 0; n < in.size(); n += every(in)) CHECK(alpha(in[n]) == 0.0f);
    for (size_t n = 0; n < out.size(); n += every(out)) CHECK(alpha(out[n]) == doctest::Approx(0.8f));
}

TEST_CASE("fragments/catalog_window: samples just behind a window's u or v face get that face's normal as their cap normal")
{
    auto f = loadYaml(kScene);
    const auto catalog = f->evaluateAs<Catalog>("cat");
    const auto x2u = f->evaluate("cat.x2u");
    const glm::vec2 u{0.3f, 0.6f}, v{0.2f, 0.7f};
    // A ray from `back` (inside the window) to `x` (past its face): the cap reaches back to it.
    auto run = [&](const glm::vec3& back, const glm::vec3& x, float cap, const std::string& output) {
        const Json params = {{"object", 1}, {"u", {u.x, u.y}}, {"v", {v.x, v.y}}, {"t", {0.0, 1.0}}, {"cap", cap}};
        ProbeCase c;
        c.inputs["color"] = glm::vec4(0.2f, 0.4f, 0.6f, 1.0f);
        c.inputs["x2u"] = x2u;
        c.position = x;
        c.direction = glm::normalize(x - back);
        return runFragment("catalog_window", params, c, output);
    };
    // A face's normal: square to the face's two directions in the world, the derivatives of
    // u2x along the two coordinates the face keeps (not the chord across it, which leans
    // wherever the spokes do).
    auto faceNormal = [&](float uu, float vv, float t, int held) {
        auto d = [&](int axis) {
            glm::vec3 a(uu, vv, t), b(uu, vv, t);
            a[axis] -= 0.01f, b[axis] += 0.01f;
            return catalog->toWorld(1, b.x, b.y, b.z) - catalog->toWorld(1, a.x, a.y, a.z);
        };
        return glm::normalize(glm::cross(d(held == 0 ? 1 : 0), d(2)));
    };
    // Not nearer the axis: about 3 voxels from it (t = 0.3) trilinear x2u orients a v face only
    // roughly (0.71 against the face's normal where the world-signed frame puts v = 0.7).
    for (float t : {0.45f, 0.7f}) {
        CAPTURE(t);
        for (float vv : {0.3f, 0.45f, 0.6f}) {
            CAPTURE(vv);
            // Out of the window through its u = 0.6 face, along the object.
            const glm::vec3 back = catalog->toWorld(1, u.y - 0.05f, vv, t), x = catalog->toWorld(1, u.y + 0.03f, vv, t);
            const float reach = glm::length(x - back);
            CHECK(run(back, x, reach, "windowed").a == doctest::Approx(1.0f));  // kept: capped, not cut
            const glm::vec3 n(run(back, x, reach, "cap_normal"));
            CHECK(glm::length(n) == doctest::Approx(1.0f).epsilon(0.01));
            CHECK(std::abs(glm::dot(n, faceNormal(u.y, vv, t, 0))) > 0.85f);
            // The same sample with a cap too short to reach the window: no cap.
            CHECK(glm::length(glm::vec3(run(back, x, 0.2f * reach, "cap_normal"))) == 0.0f);
        }
        for (float uu : {0.4f, 0.5f}) {
            CAPTURE(uu);
            // Out through its v = 0.7 face, around the object.
            const glm::vec3 back = catalog->toWorld(1, uu, v.y - 0.06f, t), x = catalog->toWorld(1, uu, v.y + 0.04f, t);
            const glm::vec3 n(run(back, x, glm::length(x - back), "cap_normal"));
            CHECK(glm::length(n) == doctest::Approx(1.0f).epsilon(0.01));
            CHECK(std::abs(glm::dot(n, faceNormal(uu, v.y, t, 1))) > 0.85f);
        }
    }
    // A ray that never crossed the window: no cap.
    const glm::vec3 a = catalog->toWorld(1, 0.8f, 0.9f, 0.5f), b = catalog->toWorld(1, 0.9f, 0.9f, 0.5f);
    CHECK(glm::length(glm::vec3(run(a, b, glm::length(b - a), "cap_normal"))) == 0.0f);
}

TEST_CASE("fragments/catalog_window: in the ray caster a window's floor is lit as a cap, and only the window's pixels change")
{
    // The tube, solid and uniform (phong leaves its flat inside unshaded), seen from the front
    // with the outer half of its wall cut away over u in [0.3, 0.7], all around: a core at t = 0.5.
    const std::string dir = (shaderDir() / "fragments").string();
    auto scene = [&](double cap, const std::string& extra = "") {
        return kScene + "  colour: {type: shader.fragment, file: " + dir + "/catalog_uvt.glsl, inputs: {x2u: cat.x2u}, params: {opacity: 1}}\n"
               "  cut: {type: shader.fragment, file: " + dir + "/catalog_window.glsl, inputs: {color: colour.color, x2u: cat.x2u},"
               " params: {u: [0.3, 0.7], v: [0.0, 1.0], t: [0.5, 1.0], cap: " + std::to_string(cap) + "}}\n"
               "  grad: {type: shader.fragment, file: " + dir + "/gradient.glsl, inputs: {volume: arc.intensity}}\n"
               "  lit: {type: shader.fragment, file: " + dir + "/phong.glsl,"
               " inputs: {color: cut.windowed, gradient: grad.gradient, cut_normal: cut.cap_normal}, params: {min_gradient: 50}}\n"
               "  view: {type: compositor.raycast, volume: arc.intensity, color: lit.shaded, step: 0.5" + extra + "}\n";
    };
    auto uncut = kScene + "  colour: {type: shader.fragment, file: " + dir + "/catalog_uvt.glsl, inputs: {x2u: cat.x2u}, params: {opacity: 1}}\n"
                 "  grad: {type: shader.fragment, file: " + dir + "/gradient.glsl, inputs: {volume: arc.intensity}}\n"
                 "  lit: {type: shader.fragment, file: " + dir + "/phong.glsl, inputs: {color: colour.color, gradient: grad.gradient}, params: {min_gradient: 50}}\n"
                 "  view: {type: compositor.raycast, volume: arc.intensity, color: lit.shaded, step: 0.5}\n";
    FrameRequest r;
    r.size = {96, 96};
    r.background = {0, 0, 0, 1};
    r.camera.elevation = 0;
    r.camera.distance = 450;
    auto capped = loadYaml(scene(2.0)), flat = loadYaml(scene(0.0)), whole = loadYaml(uncut);
    const Frame a = renderView(*capped, "view", r), b = renderView(*flat, "view", r), w = renderView(*whole, "view", r);
    int changed = 0, changedOutsideWindow = 0, windowPixels = 0;
    for (size_t p = 0; p < a.rgba.size() / 4; ++p) {
        float dCap = 0, dWindow = 0;
        for (int c = 0; c < 3; ++c) {
            dCap = std::max(dCap, std::abs(a.rgba[4 * p + c] - b.rgba[4 * p + c]));
            dWindow = std::max(dWindow, std::abs(b.rgba[4 * p + c] - w.rgba[4 * p + c]));
        }
        const bool inWindow = dWindow > 0.02f;  // the window changed what this pixel shows
        windowPixels += inWindow;
        changed += dCap > 0.05f;
        changedOutsideWindow += dCap > 0.05f && !inWindow;
    }
    CAPTURE(windowPixels);
    CAPTURE(changed);
    CAPTURE(changedOutsideWindow);
    CHECK(windowPixels > 300);  // 548 here
    CHECK(changed > windowPixels / 4);          // the floor is shaded now
    CHECK(changedOutsideWindow < changed / 20); // and nothing else changed
    // Run only inside the object's box (the ray caster's regions), it gives the same picture.
    const Frame everywhere = renderView(*loadYaml(scene(2.0, ", regions: off")), "view", r);
    CHECK(capped->evaluate("view")->describe().find("1 region boxes") != std::string::npos);
    CHECK(a.rgba == everywhere.rgba);
}

TEST_CASE("fragments/catalog_window: a range outside [0, 1] is an error at its line")
{
    const std::string dir = (shaderDir() / "fragments").string();
    const SceneError e = expectSceneError(kScene + "  look: {type: shader.fragment, file: " + dir + "/catalog_uvt.glsl, inputs: {x2u: cat.x2u}}\n"
                                          "  win:\n    type: shader.fragment\n    file: " + dir + "/catalog_window.glsl\n"
                                          "    inputs: {color: look.color, x2u: cat.x2u}\n    params: {u: [0.2, 1.4]}\n");
    CHECK(e.nodeId() == "win");
    CHECK(e.line() == 11);  // its params line
    CHECK(e.message().find("1.4") != std::string::npos);
}
