#include <doctest/doctest.h>

#include "runtime/model/camera.h"
#include "tests/support/harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {
// A camera 500 mm in front (anterior, -y in LPS) of the origin, looking at it, up superior.
Intrinsics kIntrinsics{{800.0, 820.0}, {319.5, 239.5}, 0.0, {640, 480}};
Pose kFront{{0.0, -500.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}};

glm::dvec2 pixelOf(const PhotoCamera& c, const glm::dvec3& x) { return c.project(x) * glm::dvec2(c.photoSize) - 0.5; }

const std::string kHead = "mgr: 1\nnodes:\n  cam:\n    type: camera.planar\n";
}  // namespace

TEST_CASE("nodes/camera.planar: the optical axis hits the principal point, up is toward the top row")
{
    const PhotoCamera c = planarCamera(kIntrinsics, kFront);
    CHECK(pixelOf(c, {0, 0, 0}).x == doctest::Approx(319.5));
    CHECK(pixelOf(c, {0, 0, 0}).y == doctest::Approx(239.5));
    // 10 mm superior at 500 mm depth: 820 * 10 / 500 = 16.4 pixels up (smaller y).
    CHECK(pixelOf(c, {0, 0, 10}).y == doctest::Approx(239.5 - 16.4));
    // Seen from the front, the patient's left (+x) is on the photo's right.
    CHECK(pixelOf(c, {10, 0, 0}).x == doctest::Approx(319.5 + 16.0));
    CHECK(c.forward.y == doctest::Approx(1.0));
    CHECK(c.facing({0, 0, 0}).y == doctest::Approx(-1.0));
    CHECK(c.centre.y == doctest::Approx(-500.0));
    CHECK(c.sees({0, 0, 0}));
    CHECK_FALSE(c.sees({0, -600, 0}));  // behind the camera
    CHECK_FALSE(c.sees({400, 0, 0}));   // beside the frame
}

TEST_CASE("nodes/camera.planar: a calibrated 3 x 4 matrix reproduces its pixels (MVP X / w), scaled or negated")
{
    // P = K [R | t] written out by hand for the front camera with skew 2: R rows right (+x),
    // down (-z), forward (+y); t = -R C = (0, 0, 500).
    const ProjectionRows p{glm::dvec4(800, 319.5, -2, 500 * 319.5), glm::dvec4(0, 239.5, -820, 500 * 239.5), glm::dvec4(0, 1, 0, 500)};
    const glm::dvec3 points[] = {{0, 0, 0}, {30, 40, -25}, {-60, -100, 70}};
    for (double scale : {1.0, 0.01, -3.0}) {
        ProjectionRows scaled = p;
        for (auto& row : scaled) row *= scale;
        const PhotoCamera c = planarCamera(scaled, {640, 480});
        CAPTURE(scale);
        for (const glm::dvec3& x : points) {
            const double w = glm::dot(p[2], glm::dvec4(x, 1.0));
            CHECK(pixelOf(c, x).x == doctest::Approx(glm::dot(p[0], glm::dvec4(x, 1.0)) / w));
            CHECK(pixelOf(c, x).y == doctest::Approx(glm::dot(p[1], glm::dvec4(x, 1.0)) / w));
            CHECK(c.sees(x));
        }
        CHECK(c.forward.y == doctest::Approx(1.0));
        CHECK(c.centre.y == doctest::Approx(-500.0));
    }
    // The same camera from intrinsics and pose: the same pixels.
    Intrinsics k = kIntrinsics;
    k.skew = 2.0;
    const PhotoCamera fromPose = planarCamera(k, kFront), fromMatrix = planarCamera(p, {640, 480});
    for (const glm::dvec3& x : points) {
        CHECK(fromPose.project(x).x == doctest::Approx(fromMatrix.project(x).x));
        CHECK(fromPose.project(x).y == doctest::Approx(fromMatrix.project(x).y));
    }
}

TEST_CASE("nodes/camera.planar: a point on a pixel's ray projects back to that pixel (round trip)")
{
    const PhotoCamera c = planarCamera(kIntrinsics, Pose{{120, -400, 80}, {10, 5, -20}, {0, 0, 1}});
    // The ray through pixel (100, 400): back through K^-1, into the world by the camera's axes.
    const glm::dvec3 forward = c.forward, right = glm::normalize(glm::cross(forward, glm::dvec3(0, 0, 1))), down = glm::cross(forward, right);
    const glm::dvec3 ray = forward + (100 - 319.5) / 800.0 * right + (400 - 239.5) / 820.0 * down;
    for (double depth : {50.0, 300.0, 900.0}) {
        const glm::dvec2 px = pixelOf(c, c.centre + depth * ray);
        CHECK(px.x == doctest::Approx(100.0));
        CHECK(px.y == doctest::Approx(400.0));
    }
}

TEST_CASE("nodes/camera.planar: singular cameras are errors at their lines")
{
    SceneError e = expectSceneError(kHead + "    size: [640, 480]\n    focal: [0, 800]\n    position: [0, -500, 0]\n    look_at: [0, 0, 0]\n");
    CHECK(e.nodeId() == "cam");
    CHECK(e.line() == 6);
    CHECK(e.message().find("focal") != std::string::npos);
    e = expectSceneError(kHead + "    size: [640, 480]\n    focal: [800, 800]\n    position: [0, -500, 0]\n    look_at: [0, -500, 0]\n");
    CHECK(e.line() == 8);
    e = expectSceneError(kHead + "    size: [640, 480]\n    focal: [800, 800]\n    position: [0, -500, 0]\n    look_at: [0, 0, 0]\n    up: [0, 2, 0]\n");
    CHECK(e.line() == 9);
    CHECK(e.message().find("parallel") != std::string::npos);
    e = expectSceneError(kHead + "    size: [0, 480]\n    focal: [800, 800]\n    position: [0, -500, 0]\n    look_at: [0, 0, 0]\n");
    CHECK(e.line() == 5);
    // A matrix whose left 3 x 3 is singular (its first two rows parallel).
    e = expectSceneError(kHead + "    size: [640, 480]\n    matrix: [[1, 2, 3, 4], [2, 4, 6, 1], [0, 1, 0, 500]]\n");
    CHECK(e.line() == 6);
    CHECK(e.message().find("singular") != std::string::npos);
}
