#include <doctest/doctest.h>

#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {
// A ball of label 1 (radius 10 mm) on a 1 mm grid.
glm::vec4 at(float x, int label = 0, double width = 1.0)
{
    static auto f = loadYaml("mgr: 1\nnodes:\n  p: {type: image.phantom, kind: ellipsoid, size: [40, 40, 40], spacing: [1, 1, 1],"
                             " ellipsoid: {radii: [10, 10, 10], label: 1}}\n");
    ProbeCase c;
    c.inputs["color"] = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
    c.inputs["labels"] = f->evaluate("p.labels");
    c.position = {x, 0.2f, 0.3f};
    return runFragment("label_outline", {{"width", width}, {"line", {1.0, 0.0, 0.0, 1.0}}, {"label", label}}, c);
}
}  // namespace

TEST_CASE("fragments/label_outline: the line lies where the label changes within its width, nowhere else")
{
    CHECK(at(0.0f).r == doctest::Approx(0.5));    // the ball's middle
    CHECK(at(-15.0f).r == doctest::Approx(0.5));  // air
    CHECK(at(9.7f).r == doctest::Approx(1.0));    // at the boundary (x = 10)
    CHECK(at(10.3f).r == doctest::Approx(1.0));
    CHECK(at(8.0f).r == doctest::Approx(0.5));    // 2 mm in: outside a 1 mm line ...
    CHECK(at(8.0f, 0, 3.0).r == doctest::Approx(1.0));  // ... inside a 3 mm one
    CHECK(at(9.7f, 2).r == doctest::Approx(0.5));  // only label 2: the ball is not outlined
    CHECK(at(9.7f, 1).g == doctest::Approx(0.0));
}
