#include <doctest/doctest.h>

#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {

// 2 Gy per mm along x: 40 x 8 x 8 voxels of 1 mm from x = 0.5, so dose(x) = 2x.
std::shared_ptr<Volume> rampDose()
{
    Geometry g;
    g.size = {40, 8, 8};
    g.origin = {0.5, 0.5, 0.5};
    auto v = std::make_shared<Volume>(Volume::allocate(g, ScalarType::F32));
    for (int k = 0; k < 8; ++k)
        for (int j = 0; j < 8; ++j)
            for (int i = 0; i < 40; ++i) v->set(v->index(i, j, k), 0, 2.0 * (i + 0.5));
    v->computeRange();
    return v;
}

glm::vec4 at(float x, const Json& params, const std::string& output = "")
{
    ProbeCase c;
    c.inputs["color"] = glm::vec4(0.5f, 0.5f, 0.5f, 0.2f);
    c.inputs["dose"] = PortValuePtr(rampDose());
    c.position = {x, 4.0f, 4.0f};
    return runFragment("isodose", params, c, output);
}

}  // namespace

TEST_CASE("fragments/isodose: a line within width mm of each level, by the dose gradient, levels of 0 unused")
{
    const Json p = {{"levels", {20.0, 50.0, 0.0, 0.0}}, {"width", 1.0}, {"color1", {0.0, 0.0, 1.0}}, {"color2", {1.0, 0.0, 0.0}}};
    CHECK(at(10.0f, p, "line").x == 1.0f);   // 20 Gy
    CHECK(at(10.8f, p, "line").x == 1.0f);   // 0.8 mm from it
    CHECK(at(11.3f, p, "line").x == 0.0f);   // 1.3 mm
    CHECK(at(25.2f, p, "line").x == 2.0f);   // 50 Gy
    CHECK(at(17.0f, p, "line").x == 0.0f);   // between levels
    const glm::vec4 on = at(10.0f, p);
    CHECK(on == glm::vec4(0, 0, 1, 1));       // the level's colour, opaque
    CHECK(at(17.0f, p) == glm::vec4(0.5f, 0.5f, 0.5f, 0.2f));  // the colour as it was
    // Wider lines reach further; outside the grid nothing is drawn.
    CHECK(at(11.3f, {{"levels", {20.0, 0.0, 0.0, 0.0}}, {"width", 2.0}}, "line").x == 1.0f);
    CHECK(at(-5.0f, {{"levels", {1.0, 0.0, 0.0, 0.0}}, {"width", 20.0}}, "line").x == 0.0f);
}
