#include <doctest/doctest.h>

#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {
glm::vec4 tone(glm::vec3 gradient)
{
    ProbeCase c;
    c.inputs["color"] = glm::vec4(0.0f, 0.0f, 0.0f, 0.4f);  // black: the tones alone
    c.inputs["gradient"] = gradient;
    c.direction = {0, 0, -1};
    return runFragment("gooch", {{"cool", {0.0, 0.0, 1.0}}, {"warm", {1.0, 1.0, 0.0}}}, c);
}
}  // namespace

TEST_CASE("fragments/gooch: l.n = 1 gives the cool tone, l.n = 0 the mean, opacity is kept")
{
    const glm::vec4 facing = tone({0, 0, 100});
    CHECK(facing.b == doctest::Approx(1.0));
    CHECK(facing.r == doctest::Approx(0.0));
    CHECK(facing.a == doctest::Approx(0.4));
    const glm::vec4 side = tone({100, 0, 0});
    CHECK(side.r == doctest::Approx(0.5).epsilon(1e-3));
    CHECK(side.b == doctest::Approx(0.5).epsilon(1e-3));  // the weights sum to 1
}
