#include <doctest/doctest.h>

#include "nodes/compositor/surfaces.h"
#include "runtime/glsl/program_builder.h"
#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {

std::string fragmentFile(const std::string& name) { return (shaderDir() / "fragments" / (name + ".glsl")).string(); }

// A 40 mm box holding a ball (1000 HU) in air; a cut plane through it shows the CT's value in
// grey (window 0 +- 1000), opaque; the ray caster draws the ball faintly.
std::string scene(const std::string& plane, const std::string& layerExtra = "", const std::string& viewExtra = "",
                  const std::string& color = "g.color")
{
    return "mgr: 1\nnodes:\n"
           "  p: {type: image.phantom, kind: ellipsoid, size: [40, 40, 40], spacing: [1, 1, 1], ellipsoid: {radii: [10, 10, 10], value: 1000}}\n"
           "  v: {type: shader.fragment, file: " + fragmentFile("sample") + ", inputs: {volume: p.intensity}}\n"
           "  w: {type: shader.fragment, file: " + fragmentFile("window") + ", inputs: {value: v.value}, params: {center: 0, width: 2000}}\n"
           "  g: {type: shader.fragment, file: " + fragmentFile("grayscale") + ", inputs: {level: w.windowed}, params: {opacity: 1.0}}\n"
           "  red_tf: {type: transfer.function, points: [[-1000, 0, 0, 0, 0], [0, 0, 0, 0, 0], [500, 1, 0, 0, 1], [1000, 1, 0, 0, 1]]}\n"
           "  red: {type: shader.fragment, file: " + fragmentFile("tf1d") + ", inputs: {value: v.value, lut: red_tf}}\n"
           "  faint: {type: shader.fragment, file: " + fragmentFile("grayscale") + ", inputs: {level: w.windowed}, params: {opacity: 0.02}}\n"
           "  cut: {type: shape.plane, " + plane + "}\n"
           "  section: {type: shader.plane, plane: cut, volume: p.intensity, color: " + color + layerExtra + "}\n"
           "  view: {type: compositor.raycast, volume: p.intensity, color: faint.color, jitter: 0, surfaces: [section]" + viewExtra + "}\n";
}

Frame render(SceneFixture& f, double azimuth = 0)
{
    FrameRequest r;
    r.size = {64, 64};
    r.background = {0, 0, 0, 1};
    r.camera.projection = Projection::Orthographic;
    r.camera.target = glm::dvec3(0.0);
    r.camera.distance = 100.0;
    r.camera.azimuth = azimuth;
    return renderView(f, "view", r);
}

float red(const Frame& f, int x, int y) { return f.rgba[4 * static_cast<size_t>(y * f.size.x + x)]; }

}  // namespace

TEST_CASE("nodes/shader.plane: the plane's polygon is its cut through the volume's box")
{
    auto f = loadYaml(scene("orientation: coronal, position: 0"));
    const auto layer = f->evaluateAs<SurfaceLayer>("section");
    CHECK(layer->triangles == 4);  // a square: four triangles fanned from its centre
    CHECK(layer->bounds.radius == doctest::Approx(std::sqrt(2.0) * 19.5).epsilon(0.01));  // voxel centres span 39 mm
    auto oblique = loadYaml(scene("point: [0, 0, 0], normal: [1, 1, 1]"));
    CHECK(oblique->evaluateAs<SurfaceLayer>("section")->triangles == 6);  // a hexagon
}

TEST_CASE("nodes/shader.plane: a cut plane shows its fragments' colour where it is, in front of the volume behind it")
{
    // Facing the camera (coronal, seen from the front): the ball's section, 1000 HU, is white,
    // the air around it black; 0.837 mm per pixel, column 32 at x = 0.
    auto f = loadYaml(scene("orientation: coronal, position: 0"));
    const Frame frame = render(*f);
    CHECK(red(frame, 32, 32) == doctest::Approx(1.0).epsilon(0.01));
    CHECK(red(frame, 32 + 8, 32) == doctest::Approx(1.0).epsilon(0.01));   // x = 7 mm: inside the ball
    CHECK(red(frame, 32 + 14, 32) < 0.05f);                               // x = 12 mm: air
    // Turned edge-on (seen from the side) the plane is a line: the ball's faint volume shows.
    const Frame side = render(*f, 90);
    CHECK(red(side, 20, 32) < 0.5f);
    // Coloured red inside the ball (a transfer function) and put across it: at y = -5 only the
    // 5 mm of faint grey volume in front of it lie over its red, at y = 5 the 15 mm.
    auto front = loadYaml(scene("orientation: coronal, position: -5", "", "", "red.color"));
    auto back = loadYaml(scene("orientation: coronal, position: 5", "", "", "red.color"));
    const Frame f1 = render(*front), f2 = render(*back);
    auto green = [](const Frame& f) { return f.rgba[4 * static_cast<size_t>(32 * f.size.x + 32) + 1]; };
    CHECK(red(f1, 32, 32) == doctest::Approx(1.0).epsilon(0.02));
    CHECK(red(f2, 32, 32) == doctest::Approx(1.0).epsilon(0.02));
    CHECK(green(f1) == doctest::Approx(1.0 - std::pow(0.98, 5.0)).epsilon(0.3));
    CHECK(green(f2) == doctest::Approx(1.0 - std::pow(0.98, 15.0)).epsilon(0.15));
    CHECK(green(f2) > green(f1) + 0.1f);
}

TEST_CASE("nodes/shader.plane: the compositor's clips cut a cut plane unless it says clipped: false")
{
    // A clip removing y > 0 (behind the ball's middle) and a plane at y = 5 in the removed part.
    const std::string back = "  back: {type: shape.plane, orientation: coronal, position: 0}\n";
    auto cut = loadYaml(scene("orientation: coronal, position: 5", "", ", clip: [back]") + back);
    auto standing = loadYaml(scene("orientation: coronal, position: 5", ", clipped: false", ", clip: [back]") + back);
    CHECK(red(render(*cut), 32, 32) < 0.3f);                                // the front half's faint volume only
    CHECK(red(render(*standing), 32, 32) == doctest::Approx(1.0).epsilon(0.02));  // the ball's section at y = 5, white
}

TEST_CASE("nodes/shader.plane: a plane that misses the volume's box is an error at the node")
{
    const SceneError e = expectSceneError(scene("orientation: axial, position: 80"));
    CHECK(e.nodeId() == "section");
    CHECK(e.message().find("does not cross the box") != std::string::npos);
}
