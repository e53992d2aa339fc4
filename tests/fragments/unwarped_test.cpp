#include <doctest/doctest.h>

#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;

TEST_CASE("fragments/unwarped: the point before warps, not the warped one")
{
    ProbeCase c;
    c.position = {1, 2, 3};
    c.unwarped = glm::vec3(7, 8, 9);
    const glm::vec4 r = runFragment("unwarped", {}, c);
    CHECK(glm::vec3(r) == glm::vec3(7, 8, 9));
}

// In a compositor with a warp: tests/fragments/warp_pull_test.cpp (a dose fixed in world).
