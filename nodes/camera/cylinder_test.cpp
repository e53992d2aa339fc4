#include <doctest/doctest.h>

#include "runtime/model/camera.h"
#include "tests/support/harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {
// Program 12's frame: the axis along z through (5, -3, 10), theta = 0 along x.
PhotoCamera programTwelve(double phi)
{
    CylinderMap m;
    m.origin = {5, -3, 10};
    m.axis = {0, 0, 2};
    m.reference = {1, 0, 0.5};  // made square to the axis: x
    m.kappa = 0.01;
    m.phi = phi;
    return cylinderCamera(m);
}
}  // namespace

TEST_CASE("nodes/camera.cylinder: offsets (r, 0), (0, r), (0, -r) give phi, 0.25 + phi, 0.75 + phi (notes 4.7)")
{
    for (double phi : {0.0, 0.1, 0.6}) {
        const PhotoCamera c = programTwelve(phi);
        CAPTURE(phi);
        for (double r : {0.5, 40.0}) {
            const glm::dvec3 o = c.cylinder.origin;
            CHECK(c.project(o + glm::dvec3(r, 0, 0)).x == doctest::Approx(phi - std::floor(phi)));
            CHECK(c.project(o + glm::dvec3(0, r, 0)).x == doctest::Approx(std::fmod(0.25 + phi, 1.0)));
            CHECK(c.project(o + glm::dvec3(0, -r, 0)).x == doctest::Approx(std::fmod(0.75 + phi, 1.0)));
            CHECK(c.project(o + glm::dvec3(-r, 0, 0)).x == doctest::Approx(std::fmod(0.5 + phi, 1.0)));
        }
    }
    // theta stays in [0, 1) all the way round, and p does not depend on the distance.
    const PhotoCamera c = programTwelve(0.0);
    for (int k = 0; k < 64; ++k) {
        const double a = 6.283185307179586 * (k + 0.5) / 64;
        const double p = c.project(c.cylinder.origin + 30.0 * glm::dvec3(std::cos(a), std::sin(a), 0)).x;
        CHECK(p >= 0.0);
        CHECK(p < 1.0);
        CHECK(p == doctest::Approx((k + 0.5) / 64));
    }
}

TEST_CASE("nodes/camera.cylinder: q is 0.5 at the origin and falls by kappa per mm up the axis, and the axis itself is guarded")
{
    const PhotoCamera c = programTwelve(0.25);
    const glm::dvec3 o = c.cylinder.origin;
    CHECK(c.project(o + glm::dvec3(20, 0, 0)).y == doctest::Approx(0.5));
    CHECK(c.project(o + glm::dvec3(20, 0, 30)).y == doctest::Approx(0.2));
    CHECK(c.project(o + glm::dvec3(20, 0, -30)).y == doctest::Approx(0.8));
    CHECK_FALSE(c.sees(o + glm::dvec3(20, 0, 60)));  // above the photo's top row
    // On the axis (rho = 0): theta is taken as 0, p = phi, and nothing is NaN.
    CHECK(c.project(o + glm::dvec3(0, 0, 10)).x == doctest::Approx(0.25));
    CHECK(glm::length(c.facing(o)) == doctest::Approx(0.0));
    // The facing direction is radial: out from the axis, square to it.
    CHECK(c.facing(o + glm::dvec3(0, -7, 12)).y == doctest::Approx(-1.0));
}

TEST_CASE("nodes/camera.cylinder: a zero or non-finite axis, a reference along it and kappa <= 0 are errors at their lines")
{
    const std::string head = "mgr: 1\nnodes:\n  wrap:\n    type: camera.cylinder\n    origin: [0, 0, 0]\n";
    SceneError e = expectSceneError(head + "    axis: [0, 0, 0]\n");
    CHECK(e.nodeId() == "wrap");
    CHECK(e.line() == 6);
    e = expectSceneError(head + "    axis: [0, 0, 1]\n    reference: [0, 0, -3]\n");
    CHECK(e.line() == 7);
    e = expectSceneError(head + "    kappa: 0\n");
    CHECK(e.line() == 6);
    CHECK(e.message().find("kappa") != std::string::npos);
    e = expectSceneError(head + "    kappa: -0.1\n");
    CHECK(e.line() == 6);
    e = expectSceneError(head + "    axis: [.nan, 0, 1]\n");
    CHECK(e.line() == 6);
}
