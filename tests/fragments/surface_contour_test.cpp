#include <doctest/doctest.h>

#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {
glm::vec4 outlined(glm::vec3 normal, double fill)
{
    ProbeCase c;
    c.inputs["color"] = glm::vec4(1.0f, 1.0f, 1.0f, 1.0f);
    c.direction = {0, 0, 1};
    c.normal = normal;
    return runFragment("surface_contour", {{"line", {1.0, 0.0, 0.0, 1.0}}, {"fill", fill}}, c);
}
}  // namespace

// One probe pixel has no screen-space neighbours: the line's width is then below a pixel, and
// only the silhouette itself (n . v = 0) is drawn as line.
TEST_CASE("fragments/surface_contour: the silhouette takes the line colour, the face keeps its own")
{
    const glm::vec4 edge = outlined({1, 0, 0}, 1.0);
    CHECK(edge.r == doctest::Approx(1.0));
    CHECK(edge.g == doctest::Approx(0.0));
    const glm::vec4 face = outlined({0, 0, -1}, 1.0);
    CHECK(face.g == doctest::Approx(1.0));
    CHECK(face.a == doctest::Approx(1.0));
    const glm::vec4 lineOnly = outlined({0, 0, -1}, 0.0);
    CHECK(lineOnly.a == doctest::Approx(0.0));  // fill 0: nothing between the lines
    CHECK(outlined({1, 0, 0}, 0.0).a == doctest::Approx(1.0));
}
