#include <doctest/doctest.h>

#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;

TEST_CASE("fragments/surface_uvt: red = u, green = v, blue = t, clamped to [0, 1]")
{
    ProbeCase c;
    c.uvt = {0.25f, 0.75f, 1.5f};
    const glm::vec4 out = runFragment("surface_uvt", {{"alpha", 0.5}}, c);
    CHECK(out.r == doctest::Approx(0.25));
    CHECK(out.g == doctest::Approx(0.75));
    CHECK(out.b == doctest::Approx(1.0));  // t of a collar is clamped
    CHECK(out.a == doctest::Approx(0.5));
}
