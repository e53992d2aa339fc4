#include <doctest/doctest.h>

#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;

TEST_CASE("fragments/tf1d: control points in HU come back at their values")
{
    auto f = loadYaml("mgr: 1\nnodes:\n  tf: {type: transfer.function, samples: 1001,"
                      " points: [[-1000, 0, 0, 0, 0], [0, 1, 0, 0, 0.5], [1000, 1, 1, 1, 1]]}\n");
    const PortValuePtr table = f->evaluate("tf");
    ProbeCase c;
    c.inputs["lut"] = table;
    for (const auto& [value, r, g, a] : std::vector<std::tuple<float, float, float, float>>{
             {-1000, 0, 0, 0}, {-500, 0.5f, 0, 0.25f}, {0, 1, 0, 0.5f}, {500, 1, 0.5f, 0.75f}, {2000, 1, 1, 1}}) {
        const float at = value;  // CAPTURE is a lambda: clang 14 cannot capture a structured binding
        CAPTURE(at);
        c.inputs["value"] = value;
        const glm::vec4 color = runFragment("tf1d", {}, c);
        CHECK(color.r == doctest::Approx(r).epsilon(0.01));
        CHECK(color.g == doctest::Approx(g).epsilon(0.01));
        CHECK(color.a == doctest::Approx(a).epsilon(0.01));
    }
    c.inputs["value"] = 0.0f;
    CHECK(runFragment("tf1d", {{"opacity", 0.5}}, c).a == doctest::Approx(0.25).epsilon(0.01));
}
