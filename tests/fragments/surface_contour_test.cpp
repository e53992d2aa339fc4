#include <doctest/doctest.h>

#include <cmath>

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

TEST_CASE("fragments/surface_contour: with a threshold, exactly the pixels with |n . v| below it are line")
{
    for (double threshold : {0.2, 0.5}) {
        for (double angle = 0.0; angle <= 90.0; angle += 2.5) {
            const double a = angle * 3.14159265358979 / 180.0;
            ProbeCase c;
            c.inputs["color"] = glm::vec4(1.0f);
            c.direction = {0, 0, 1};
            c.normal = glm::vec3(std::sin(a), 0.0, -std::cos(a));  // |n . v| = cos(angle)
            const glm::vec4 out = runFragment("surface_contour", {{"line", {1.0, 0.0, 0.0, 1.0}}, {"fill", 0.0}, {"threshold", threshold}}, c);
            const double facing = std::abs(std::cos(a));
            CAPTURE(threshold);
            CAPTURE(angle);
            if (std::abs(facing - threshold) < 1e-4) continue;  // on the threshold itself
            CHECK(out.a == doctest::Approx(facing < threshold ? 1.0 : 0.0));
        }
    }
}
