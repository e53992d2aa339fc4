#include <doctest/doctest.h>

#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {
float alphaAt(float u, float v, const Json& params = {{"u", {0.3, 0.6}}, {"v", {0.5, 0.7}}})
{
    ProbeCase c;
    c.inputs["color"] = glm::vec4(0.2f, 0.4f, 0.6f, 0.9f);
    c.uvt = {u, v, 1.0f};
    return runFragment("surface_window", params, c).a;
}
}  // namespace

TEST_CASE("fragments/surface_window: inside the (u, v) window the surface is gone, outside it stays")
{
    CHECK(alphaAt(0.45f, 0.6f) == doctest::Approx(0.0));
    CHECK(alphaAt(0.25f, 0.6f) == doctest::Approx(0.9));  // before the window along u
    CHECK(alphaAt(0.45f, 0.75f) == doctest::Approx(0.9)); // beside it around v
    // A v range across the seam: [0.9, 0.1].
    const Json seam = {{"u", {0.0, 1.0}}, {"v", {0.9, 0.1}}};
    CHECK(alphaAt(0.5f, 0.95f, seam) == doctest::Approx(0.0));
    CHECK(alphaAt(0.5f, 0.05f, seam) == doctest::Approx(0.0));
    CHECK(alphaAt(0.5f, 0.5f, seam) == doctest::Approx(0.9));
}
