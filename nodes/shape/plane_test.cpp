#include <doctest/doctest.h>

#include "runtime/model/plane.h"
#include "tests/support/harness.h"

using namespace mgr;
using namespace mgr::test;

TEST_CASE("nodes/shape.plane: patient planes, point and normal, and flip")
{
    auto f = loadYaml("mgr: 1\nnodes:\n"
                      "  axial: {type: shape.plane, orientation: axial, position: 40}\n"
                      "  coronal: {type: shape.plane, orientation: coronal, position: -12}\n"
                      "  sagittal: {type: shape.plane, orientation: sagittal, position: 5, flip: true}\n"
                      "  free: {type: shape.plane, point: [1, 2, 3], normal: [0, 3, 4]}\n");
    const auto axial = f->evaluateAs<Plane>("axial");
    CHECK(axial->normal == glm::dvec3(0, 0, 1));
    CHECK(axial->distance({7, -3, 50}) == doctest::Approx(10.0));
    const auto coronal = f->evaluateAs<Plane>("coronal");
    CHECK(coronal->normal == glm::dvec3(0, 1, 0));
    CHECK(coronal->distance({0, 0, 0}) == doctest::Approx(12.0));
    const auto sagittal = f->evaluateAs<Plane>("sagittal");
    CHECK(sagittal->normal == glm::dvec3(-1, 0, 0));  // flipped: patient right
    CHECK(sagittal->distance({0, 0, 0}) == doctest::Approx(5.0));
    const auto free = f->evaluateAs<Plane>("free");
    CHECK(free->normal.y == doctest::Approx(0.6));
    CHECK(free->normal.z == doctest::Approx(0.8));
    CHECK(free->distance({1, 2, 3}) == doctest::Approx(0.0));
}

TEST_CASE("nodes/shape.plane: a zero normal is an error at its line")
{
    const SceneError e = expectSceneError("mgr: 1\nnodes:\n  cut: {type: shape.plane, point: [0, 0, 0], normal: [0, 0, 0]}\n");
    CHECK(e.nodeId() == "cut");
    CHECK(e.line() == 3);
    CHECK(e.message().find("must not be zero") != std::string::npos);
}
