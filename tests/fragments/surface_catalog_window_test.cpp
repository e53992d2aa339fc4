#include <doctest/doctest.h>

#include "runtime/glsl/program_builder.h"
#include "runtime/model/catalog.h"
#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {
// The bent tube phantom, fitted and catalogued, and its label surface (no (u, v, t) of its own).
const std::string kScene =
    "mgr: 1\nnodes:\n"
    "  arc: {type: image.phantom, kind: tube}\n"
    "  tube: {type: shape.medial, fit: {labels: arc.labels, kind: tube, grid: [14, 1], spokes: 16}}\n"
    "  cat: {type: catalog.scene, shapes: [tube], reference: arc.labels}\n";

std::string fragmentFile(const std::string& name) { return (shaderDir() / "fragments" / (name + ".glsl")).string(); }
}  // namespace

TEST_CASE("fragments/surface_catalog_window: a surface point the catalog puts in the window goes, one beside it stays")
{
    auto f = loadYaml(kScene);
    const auto catalog = f->evaluateAs<Catalog>("cat");
    const Json params = {{"object", 1}, {"u", {0.3, 0.6}}, {"v", {0.5, 0.7}}};
    auto alpha = [&](float u, float v, float t) {
        ProbeCase c;
        c.inputs["color"] = glm::vec4(0.2f, 0.4f, 0.6f, 0.9f);
        c.inputs["x2u"] = f->evaluate("cat.x2u");
        c.position = catalog->toWorld(1, u, v, t);
        return runFragment("surface_catalog_window", params, c).a;
    };
    // On the boundary and just outside it (a label surface lies on either side of t = 1).
    for (float t : {0.97f, 1.0f, 1.1f}) {
        CAPTURE(t);
        CHECK(alpha(0.45f, 0.6f, t) == 0.0f);
        CHECK(alpha(0.35f, 0.55f, t) == 0.0f);
        CHECK(alpha(0.2f, 0.6f, t) == doctest::Approx(0.9f));   // before the window along u
        CHECK(alpha(0.45f, 0.85f, t) == doctest::Approx(0.9f)); // beside it around v
    }
}

TEST_CASE("fragments/surface_catalog_window: a window opens in a label mesh, which has no (u, v, t)")
{
    const std::string surface =
        "  mesh: {type: shape.mesh, labels: arc.labels}\n"
        "  paint: {type: shader.fragment, file: " + fragmentFile("surface_color") + ", params: {rgba: [1, 0.5, 0.2, 1]}}\n"
        "  cut: {type: shader.fragment, file: " + fragmentFile("surface_catalog_window") + ","
        " inputs: {color: paint.color, x2u: cat.x2u}, params: {u: [0.3, 0.7], v: [0.0, 1.0]}}\n"
        "  whole_skin: {type: shader.surface, mesh: mesh, color: paint.color}\n"
        "  cut_skin: {type: shader.surface, mesh: mesh, color: cut.windowed}\n"
        "  whole: {type: compositor.surface, surfaces: [whole_skin]}\n"
        "  cut_view: {type: compositor.surface, surfaces: [cut_skin]}\n";
    auto f = loadYaml(kScene + surface);
    FrameRequest r;
    r.size = {96, 96};
    r.background = {0, 0, 0, 1};
    const Frame whole = renderView(*f, "whole", r), cut = renderView(*f, "cut_view", r);
    // All the way round between u = 0.3 and 0.7: the middle of the tube goes, both ends stay.
    const double covered = imageStats(whole).covered, left = imageStats(cut).covered;
    CAPTURE(covered);
    CAPTURE(left);
    CHECK(covered > 0.1);
    CHECK(left < 0.8 * covered);
    CHECK(left > 0.2 * covered);
}
