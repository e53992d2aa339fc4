#include <doctest/doctest.h>

#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {
glm::vec4 lit(glm::vec3 normal)
{
    ProbeCase c;
    c.inputs["color"] = glm::vec4(0.5f, 0.5f, 0.5f, 0.7f);
    c.direction = {0, 0, 1};  // looking along +z: the headlight comes from -z
    c.normal = normal;
    return runFragment("surface_phong", {{"ambient", 0.2}, {"diffuse", 0.8}, {"specular", 0.0}}, c);
}
}  // namespace

TEST_CASE("fragments/surface_phong: a surface facing the headlight is brightest, an edge-on one ambient")
{
    const glm::vec4 facing = lit({0, 0, -1});
    CHECK(facing.r == doctest::Approx(0.5));  // 0.5 * (0.2 + 0.8)
    CHECK(facing.a == doctest::Approx(0.7));
    const glm::vec4 edge = lit({1, 0, 0});
    CHECK(edge.r == doctest::Approx(0.1));  // 0.5 * 0.2
    const glm::vec4 oblique = lit(glm::normalize(glm::vec3(1, 0, -1)));
    CHECK(oblique.r > edge.r);
    CHECK(oblique.r < facing.r);
}
