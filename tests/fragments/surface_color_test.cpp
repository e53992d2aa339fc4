#include <doctest/doctest.h>

#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;

TEST_CASE("fragments/surface_color: the layer's colour, whatever the surface")
{
    ProbeCase c;
    c.uvt = {0.3f, 0.7f, 1.0f};
    const glm::vec4 out = runFragment("surface_color", {{"rgba", {0.2, 0.4, 0.6, 0.8}}}, c);
    CHECK(out.r == doctest::Approx(0.2));
    CHECK(out.g == doctest::Approx(0.4));
    CHECK(out.b == doctest::Approx(0.6));
    CHECK(out.a == doctest::Approx(0.8));
}
