#include <doctest/doctest.h>

#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;

TEST_CASE("fragments/grayscale: level is grey, alpha scales with it")
{
    ProbeCase c;
    c.inputs["level"] = 0.5f;
    const glm::vec4 v = runFragment("grayscale", {{"opacity", 0.2}}, c);
    CHECK(v.r == doctest::Approx(0.5));
    CHECK(v.a == doctest::Approx(0.1));
}

TEST_CASE("fragments/grayscale: without the ramp, alpha is the opacity at every level")
{
    ProbeCase c;
    c.inputs["level"] = 0.25f;
    const glm::vec4 v = runFragment("grayscale", {{"opacity", 0.9}, {"ramp", false}}, c);
    CHECK(v.r == doctest::Approx(0.25));
    CHECK(v.a == doctest::Approx(0.9));
}
