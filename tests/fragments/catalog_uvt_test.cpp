#include <doctest/doctest.h>

#include <algorithm>

#include "runtime/model/catalog.h"
#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {
const std::string kScene =
    "mgr: 1\nnodes:\n"
    "  ell: {type: image.phantom, kind: ellipsoid, size: [64, 48, 32], spacing: [1, 1, 1],"
    " ellipsoid: {radii: [24, 16, 8], value: 1000}}\n"
    "  slab: {type: shape.medial, fit: {labels: ell.labels, kind: slab, grid: [8, 5]}}\n"
    "  cat: {type: catalog.scene, shapes: [slab], reference: ell.labels}\n"
    "  colors: {type: transfer.label_colors, labels: cat.objects, opacity: 0.7}\n";
}

TEST_CASE("fragments/catalog_uvt: (u, v, t) as colour inside the objects, as the CPU catalog has them")
{
    auto f = loadYaml(kScene);
    const auto catalog = f->evaluateAs<Catalog>("cat");
    ProbeCase c;
    c.inputs["x2u"] = f->evaluate("cat.x2u");
    c.position = {6, 4, 6};
    const Catalog::Sample cpu = catalog->at({6, 4, 6});
    const glm::vec4 color = runFragment("catalog_uvt", {{"opacity", 0.5}}, c);
    CHECK(color.r == doctest::Approx(cpu.u).epsilon(0.02));
    CHECK(color.g == doctest::Approx(cpu.v).epsilon(0.02));
    CHECK(color.b == doctest::Approx(cpu.t).epsilon(0.05));
    CHECK(color.a == doctest::Approx(0.5));
    CHECK(runFragment("catalog_uvt", {}, c, "object").x == doctest::Approx(1));
    c.position = {0, 0, 12};  // in the collar: t between 1 and 2
    CHECK(runFragment("catalog_uvt", {}, c).a == doctest::Approx(0));
    CHECK(runFragment("catalog_uvt", {{"limit", 2.0}}, c).a > 0);
    // Just above and just below the medial sheet (z = 0): interpolated across the sheet, the
    // split mapping keeps each side's v (a plain v would average to 0.5 there).
    // Which side is the top (v < 0.5) is the fit's convention; the two sides must differ.
    c.position = {4, 3, 0.4f};
    const float above = runFragment("catalog_uvt", {}, c).g;
    c.position = {4, 3, -0.4f};
    const float below = runFragment("catalog_uvt", {}, c).g;
    CHECK(std::min(above, below) < 0.45f);
    CHECK(std::max(above, below) > 0.55f);
    c.position = {0, 0, 30};  // beyond every collar
    CHECK(runFragment("catalog_uvt", {{"limit", 2.0}}, c).a == doctest::Approx(0));
}
