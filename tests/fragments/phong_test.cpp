#include <doctest/doctest.h>

#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {
glm::vec4 shade(glm::vec3 gradient, glm::vec3 direction, const Json& params = Json::object())
{
    ProbeCase c;
    c.inputs["color"] = glm::vec4(0.5f, 0.5f, 0.5f, 0.7f);
    c.inputs["gradient"] = gradient;
    c.direction = direction;
    Json p = {{"specular", 0.0}, {"ambient", 0.2}, {"diffuse", 0.8}};
    p.update(params);
    return runFragment("phong", p, c);
}
}  // namespace

TEST_CASE("fragments/phong: a surface facing the headlight is lit fully, an oblique one less")
{
    const glm::vec4 facing = shade({0, 0, 100}, {0, 0, -1});  // gradient along +z, viewer looks down -z
    CHECK(facing.r == doctest::Approx(0.5 * (0.2 + 0.8)).epsilon(1e-3));
    CHECK(facing.a == doctest::Approx(0.7));  // shading leaves opacity alone
    const glm::vec4 oblique = shade({0, 100, 100}, {0, 0, -1});
    CHECK(oblique.r == doctest::Approx(0.5 * (0.2 + 0.8 * std::sqrt(0.5))).epsilon(1e-3));
    // Two-sided: the opposite gradient looks the same.
    CHECK(shade({0, 0, -100}, {0, 0, -1}).r == doctest::Approx(facing.r).epsilon(1e-3));
}

TEST_CASE("fragments/phong: flat regions keep their colour, highlights add white")
{
    CHECK(shade({0, 0, 0.01f}, {0, 0, -1}).r == doctest::Approx(0.5).epsilon(1e-2));
    const glm::vec4 shiny = shade({0, 0, 100}, {0, 0, -1}, {{"specular", 0.5}});
    CHECK(shiny.r == doctest::Approx(0.5 + 0.5).epsilon(1e-3));
}
