#include <doctest/doctest.h>

#include "runtime/model/importance.h"
#include "tests/support/harness.h"

using namespace mgr;
using namespace mgr::test;

TEST_CASE("nodes/shape.flashlight: a sphere with its edge, zoom, rank and interior")
{
    auto f = loadYaml("mgr: 1\nnodes:\n"
                      "  torch: {type: shape.flashlight, center: [1, -2, 30], radius: 15}\n"
                      "  wide: {type: shape.flashlight, center: [0, 0, 0], radius: 5, edge: 0, zoom: 0.5, rank: 2, interior: cull}\n");
    const auto torch = f->evaluateAs<Flashlight>("torch");
    CHECK(torch->centre == glm::dvec3(1, -2, 30));
    CHECK(torch->radius == 15.0);
    CHECK(torch->edge == 2.0);  // the default soft edge
    CHECK(torch->importance.rank == 1);
    CHECK(torch->importance.keepInterior);  // what lies between it and the camera goes, not its inside
    const auto wide = f->evaluateAs<Flashlight>("wide");
    CHECK(wide->importance.zoom == 0.5);
    CHECK(wide->importance.rank == 2);
    CHECK_FALSE(wide->importance.keepInterior);
    CHECK(torch->describe().find("radius 15") != std::string::npos);
}

TEST_CASE("nodes/shape.flashlight: a radius of 0 or less and a zoom of 1 are errors at their lines")
{
    for (const char* bad : {"radius: 0", "radius: -3", "radius: 4, zoom: 1"}) {
        CAPTURE(bad);
        const SceneError e = expectSceneError(std::string("mgr: 1\nnodes:\n  torch: {type: shape.flashlight, center: [0, 0, 0], ") + bad + "}\n");
        CHECK(e.nodeId() == "torch");
        CHECK(e.line() == 3);
    }
}
