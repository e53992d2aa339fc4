#include <doctest/doctest.h>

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
