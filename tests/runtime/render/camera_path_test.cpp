#include <doctest/doctest.h>

#include <glm/gtc/matrix_access.hpp>

#include "runtime/render/camera_path.h"
#include "runtime/render/output.h"
#include "tests/support/harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {

const Bounds kBounds{{10, -20, 30}, 100};

Camera posed(glm::dvec3 position, glm::dvec3 direction, glm::dvec3 up = {0, 0, 1})
{
    Camera c;
    c.pose = makePose(position, direction, up);
    REQUIRE(c.pose);
    return c;
}

Camera orbit(double azimuth, double elevation = 0)
{
    Camera c;
    c.azimuth = azimuth;
    c.elevation = elevation;
    return c;
}

double distance(glm::dvec3 a, glm::dvec3 b) { return glm::length(a - b); }

// The scene's output block over one node that is never evaluated.
std::unique_ptr<SceneFixture> withOutput(const std::string& output)
{
    return loadYaml("mgr: 1\nnodes:\n  body: {type: image.phantom, kind: pelvis}\noutput:\n" + output);
}

}  // namespace

TEST_CASE("runtime/render/camera: a pose looks from its position, and becomes the orbit with the same eye")
{
    const Camera c = posed({0, -300, 40}, {0.2, 1, -0.1}, {0, 0, 1});
    const View v = makeView(c, kBounds, {64, 48});
    CHECK(distance(v.eye, c.pose->position) < 1e-9);
    // The view matrix sends the eye to the origin and the forward direction to -z.
    const glm::dvec4 ahead = v.view * glm::dvec4(c.pose->position + 50.0 * c.pose->forward, 1.0);
    CHECK(ahead.x == doctest::Approx(0).epsilon(1e-9));
    CHECK(ahead.y == doctest::Approx(0).epsilon(1e-9));
    CHECK(ahead.z == doctest::Approx(-50));
    CHECK(glm::dot(c.pose->up, c.pose->forward) == doctest::Approx(0).epsilon(1e-12));
    const Camera o = orbitOf(c, kBounds);
    REQUIRE(!o.pose);
    const View w = makeView(o, kBounds, {64, 48});
    CHECK(distance(w.eye, v.eye) < 1e-6);
    CHECK(glm::dot(glm::normalize(w.target - w.eye), c.pose->forward) == doctest::Approx(1));
    // An orbit's own pose is where makeView puts its eye.
    CHECK(distance(poseOf(orbit(35, 20), kBounds).position, makeView(orbit(35, 20), kBounds, {8, 8}).eye) < 1e-9);
    CHECK_FALSE(makePose({0, 0, 0}, {0, 0, 0}, {0, 0, 1}));
    CHECK_FALSE(makePose({0, 0, 0}, {0, 0, -2}, {0, 0, 1}));
}

TEST_CASE("runtime/render/camera_path: keys are met, orbits arc about their target, poses keep their up")
{
    CameraPath arc{{{0, orbit(0)}, {1, orbit(90)}}, 11};
    const View start = makeView(orbit(0), kBounds, {8, 8});
    const double radius = distance(start.eye, start.target);
    for (int f = 0; f < arc.frames; ++f) {
        const PathSample s = sampleCameraPath(arc, pathFraction(arc, f), kBounds);
        CHECK(s.camera.azimuth == doctest::Approx(9.0 * f));
        const View v = makeView(s.camera, kBounds, {8, 8});
        CHECK(distance(v.eye, kBounds.center) == doctest::Approx(radius));  // on the arc, not its chord
        CHECK_FALSE(s.time);
    }
    // Three posed keys along a straight corridor, turning to look up it halfway.
    CameraPath tour{{{0, posed({0, 0, 0}, {0, 1, 0})}, {0.5, posed({0, 40, 0}, {0, 1, 1})}, {1, posed({0, 80, 0}, {0, 0, 1}, {0, -1, 0})}}, 9};
    tour.keys[0].time = 0.2;
    tour.keys[2].time = 1.0;
    for (const double u : {0.0, 0.5, 1.0}) {
        const PathSample s = sampleCameraPath(tour, u, kBounds);
        const Camera& key = tour.keys[static_cast<size_t>(u * 2)].camera;
        CHECK(distance(s.camera.pose->position, key.pose->position) < 1e-9);
        CHECK(glm::dot(s.camera.pose->forward, key.pose->forward) == doctest::Approx(1));
        CHECK(glm::dot(s.camera.pose->up, key.pose->up) == doctest::Approx(1));
    }
    for (int f = 0; f < tour.frames; ++f) {
        const double u = pathFraction(tour, f);
        const PathSample s = sampleCameraPath(tour, u, kBounds);
        CAPTURE(u);
        CHECK(s.camera.pose->position.x == doctest::Approx(0).epsilon(1e-9));  // collinear keys: a straight line
        CHECK(s.camera.pose->position.y == doctest::Approx(80 * u));
        CHECK(glm::length(s.camera.pose->forward) == doctest::Approx(1));
        CHECK(glm::dot(s.camera.pose->up, s.camera.pose->forward) == doctest::Approx(0).epsilon(1e-9));
        REQUIRE(s.time);
        CHECK(*s.time == doctest::Approx(0.2 + 0.8 * u));
    }
    // Halfway between the first two keys the view has turned halfway: 22.5 degrees up.
    const PathSample quarter = sampleCameraPath(tour, 0.25, kBounds);
    CHECK(glm::degrees(std::asin(quarter.camera.pose->forward.z)) == doctest::Approx(22.5));
    // A mixed path (an orbit key, then a pose) goes through both eyes.
    CameraPath mixed{{{0, orbit(0)}, {1, posed({0, -30, 30}, {0, 1, 0})}}, 5};
    CHECK(distance(sampleCameraPath(mixed, 0, kBounds).camera.pose->position, start.eye) < 1e-6);
    CHECK(distance(sampleCameraPath(mixed, 1, kBounds).camera.pose->position, {0, -30, 30}) < 1e-9);
}

TEST_CASE("runtime/render/output: named cameras and paths from the scene, in file order")
{
    auto f = withOutput(R"(  camera: inside
  cameras:
    front: {azimuth: 0, elevation: 10, fov: 40}
    inside: {position: [0, -40, 0], look_at: [0, 0, 0], fov: 70}
  paths:
    tour:
      frames: 30
      keys:
        - {camera: front, time: 0}
        - {camera: {position: [0, -20, 0], direction: [0, 1, 0]}}
        - {camera: inside, time: 1}
)");
    const FrameRequest r = outputRequest(f->scene);
    REQUIRE(r.camera.pose);
    CHECK(r.camera.fov == 70);
    CHECK(r.camera.pose->forward.y == doctest::Approx(1));
    CHECK(cameraNames(f->scene) == std::vector<std::string>{"front", "inside"});
    CHECK(pathNames(f->scene) == std::vector<std::string>{"tour"});
    CHECK(namedCamera(f->scene, "front")->elevation == 10);
    CHECK_FALSE(namedCamera(f->scene, "back"));
    const auto path = namedPath(f->scene, "tour");
    REQUIRE(path);
    CHECK(path->frames == 30);
    REQUIRE(path->keys.size() == 3);
    CHECK(path->keys[1].at == 0.5);  // evenly spaced without 'at'
    CHECK(path->keys[1].camera.pose->position.y == -20);
    CHECK_FALSE(path->keys[1].time);
    CHECK(*path->keys[2].time == 1);
}

TEST_CASE("runtime/render/output: a wrong camera or path is an error at its line")
{
    struct Bad {
        const char* output;
        int line;
        const char* message;
    };
    const Bad cases[] = {
        {"  camera: {azimuth: 30, position: [0, 0, 0], look_at: [0, 1, 0]}\n", 5, "give one kind"},
        {"  camera: {position: [0, 0, 0]}\n", 5, "one of 'look_at'"},
        {"  camera: {look_at: [0, 0, 0]}\n", 5, "needs 'position'"},
        {"  camera: {position: [1, 2, 3], look_at: [1, 2, 3]}\n", 5, "no direction"},
        {"  camera: {position: [0, 0, 0], direction: [0, 0, 5]}\n", 5, "along the view"},
        {"  camera: frnt\n  cameras:\n    front: {azimuth: 10}\n", 5, "did you mean 'front'"},
        {"  camera: side\n", 5, "names none"},
        {"  cameras:\n    a: {azimuth: 1}\n  paths:\n    p:\n      keys:\n        - {at: 0, camera: a}\n        - {camera: a}\n", 10,
         "on every key or on none"},
        {"  cameras:\n    a: {azimuth: 1}\n  paths:\n    p:\n      keys:\n        - {at: 0.5, camera: a}\n        - {at: 0.5, camera: a}\n", 11,
         "must increase"},
        {"  paths:\n    p:\n      keys:\n        - {camera: {azimuth: 0}}\n        - {camera: {position: [0, 0, 0], up: [0, 1, 0], direction: [0, 2, 0]}}\n",
         9, "along the view"},
    };
    for (const Bad& bad : cases) {
        CAPTURE(bad.output);
        auto f = withOutput(bad.output);
        try {
            outputRequest(f->scene);
            FAIL("no error");
        } catch (const SceneError& e) {
            CHECK(e.mark().line == bad.line);
            CHECK(std::string(e.what()).find(bad.message) != std::string::npos);
            CHECK(std::string(e.what()).find("output.") != std::string::npos);
        }
    }
}
