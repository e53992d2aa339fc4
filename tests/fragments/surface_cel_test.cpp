#include <doctest/doctest.h>

#include <set>

#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {
float band(float cosine, int bands)
{
    ProbeCase c;
    c.inputs["color"] = glm::vec4(1.0f);
    c.direction = {0, 0, 1};
    c.normal = {std::sqrt(1.0f - cosine * cosine), 0.0f, -cosine};
    return runFragment("surface_cel", {{"bands", bands}, {"dark", 0.2}}, c).r;
}
}  // namespace

TEST_CASE("fragments/surface_cel: diffuse light in flat bands from 'dark' to full")
{
    std::set<int> levels;  // in thousandths
    for (float cosine = 0.0f; cosine <= 1.0f; cosine += 0.05f) levels.insert(static_cast<int>(std::lround(1000 * band(cosine, 3))));
    CHECK(levels == std::set<int>{200, 600, 1000});
    CHECK(band(0.05f, 3) == doctest::Approx(0.2));
    CHECK(band(1.0f, 3) == doctest::Approx(1.0));
    CHECK(band(0.3f, 1) == doctest::Approx(1.0));  // one band: unshaded
}
