#include <doctest/doctest.h>

#include <filesystem>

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

TEST_CASE("nodes/shape.plane: placed from a medial model, across its curve or along its sheet, it follows the object")
{
    auto scene = [](const std::string& centre) {
        return "mgr: 1\nnodes:\n"
               "  ell: {type: image.phantom, kind: ellipsoid, size: [80, 60, 40], spacing: [1, 1, 1], center: " + centre +
               ", ellipsoid: {center: " + centre + ", radii: [30, 20, 8]}}\n"
               "  slab: {type: shape.medial, fit: {labels: ell.labels, kind: slab, grid: [10, 6]}}\n"
               "  across: {type: shape.plane, model: slab.medial, u: 0.5}\n"
               "  along: {type: shape.plane, model: slab.medial, u: 0.5, mode: along}\n"
               "  quarter: {type: shape.plane, model: slab.medial, u: 0.25}\n";
    };
    auto f = loadYaml(scene("[0, 0, 0]"));
    const auto across = f->evaluateAs<Plane>("across");
    CHECK(std::abs(across->normal.x) > 0.95);           // square to the long axis
    CHECK(glm::length(across->point) < 2.0);           // through the middle
    const auto along = f->evaluateAs<Plane>("along");
    CHECK(std::abs(along->normal.z) > 0.95);            // the sheet is the mid-plane of the thin axis
    const auto quarter = f->evaluateAs<Plane>("quarter");
    CHECK(std::abs(quarter->point.x) > 8.0);            // a quarter of the way along
    // The same object 10 mm to the left and 5 back: the planes move with it.
    auto moved = loadYaml(scene("[10, 5, 0]"));
    const auto a2 = moved->evaluateAs<Plane>("across");
    CHECK(a2->point.x - across->point.x == doctest::Approx(10.0).epsilon(0.1));
    CHECK(a2->point.y - across->point.y == doctest::Approx(5.0).epsilon(0.1));
    CHECK(std::abs(glm::dot(a2->normal, across->normal)) > 0.99);
}

TEST_CASE("nodes/shape.plane: a tube has no sheet to be tangent to")
{
    const SceneError e = expectSceneError("mgr: 1\nnodes:\n  arc: {type: image.phantom, kind: tube}\n"
                                          "  tube: {type: shape.medial, fit: {labels: arc.labels, kind: tube, grid: [14, 1], spokes: 16}}\n"
                                          "  sheet: {type: shape.plane, model: tube.medial, mode: along}\n");
    CHECK(e.nodeId() == "sheet");
    CHECK(e.message().find("is a tube") != std::string::npos);
}

namespace {
// The thin ellipsoid slab of the test above (long axis x, sheet z = 0) and a 3 mm marker sphere
// at `at`: a neighbour for the plane to be placed toward.
std::string neighbours(const std::string& at, const std::string& plane)
{
    const std::string marker = (std::filesystem::path(MGR_TEST_DIR) / ".." / "scenes" / "meshes" / "marker.obj").string();
    return "mgr: 1\nnodes:\n"
           "  ell: {type: image.phantom, kind: ellipsoid, size: [80, 80, 60], spacing: [1, 1, 1], center: [0, 0, 0],"
           " ellipsoid: {center: [0, 0, 0], radii: [30, 20, 8]}}\n"
           "  slab: {type: shape.medial, fit: {labels: ell.labels, kind: slab, grid: [10, 6]}}\n"
           "  marker: {type: shape.mesh, file: " + marker + ", transform: {translate: " + at + "}}\n"
           "  cut: " + plane + "\n";
}
}  // namespace

TEST_CASE("nodes/shape.plane: closest_to places the plane where the model comes closest to a neighbour, holding both")
{
    // Above the slab at x = 15: across the slab there, through the gap, and through the marker.
    auto f = loadYaml(neighbours("[15, 0, 25]", "{type: shape.plane, model: slab.medial, closest_to: marker}"));
    const auto above = f->evaluateAs<Plane>("cut");
    CHECK(std::abs(above->normal.x) > 0.95);
    CHECK(above->point.x == doctest::Approx(15.0).epsilon(0.2));
    CHECK(above->point.z > 7.0);   // between the slab's top (z < 8) ...
    CHECK(above->point.z < 22.0);  // ... and the marker's bottom (z = 22)
    CHECK(std::abs(above->distance({15, 0, 25})) < 1.5);  // through the marker's centre
    // The marker on the other side: the plane follows the neighbour, not a u.
    auto g = loadYaml(neighbours("[-15, 0, 25]", "{type: shape.plane, model: slab.medial, closest_to: marker}"));
    CHECK(g->evaluateAs<Plane>("cut")->point.x == doctest::Approx(-15.0).epsilon(0.2));
    // Beside the slab (y = 30): along its sheet, z = 0, which holds the line to the marker.
    auto h = loadYaml(neighbours("[0, 30, 0]", "{type: shape.plane, model: slab.medial, closest_to: marker, mode: along}"));
    const auto beside = h->evaluateAs<Plane>("cut");
    CHECK(std::abs(beside->normal.z) > 0.95);
    CHECK(std::abs(beside->point.z) < 1.5);
    CHECK(beside->point.y > 19.0);
    CHECK(beside->point.y < 27.0);
}

TEST_CASE("nodes/shape.plane: closest_to's errors: no plane of the mode holds both points, no model, a u as well")
{
    // Above the slab, along its sheet: the sheet's normal points at the marker.
    const SceneError off = expectSceneError(neighbours("[15, 0, 25]", "{type: shape.plane, model: slab.medial, closest_to: marker, mode: along}"));
    CHECK(off.nodeId() == "cut");
    CHECK(off.line() == 6);
    CHECK(off.message().find("lies off 'slab.medial' along the plane's normal") != std::string::npos);
    const SceneError noModel = expectSceneError(neighbours("[15, 0, 25]", "{type: shape.plane, closest_to: marker, orientation: axial}"));
    CHECK(noModel.message().find("give one") != std::string::npos);
    const SceneError both = expectSceneError(neighbours("[15, 0, 25]", "{type: shape.plane, model: slab.medial, closest_to: marker, u: 0.3}"));
    CHECK(both.message().find("not both") != std::string::npos);
}
