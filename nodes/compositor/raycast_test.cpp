#include <doctest/doctest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

#include "runtime/glsl/program_builder.h"
#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {

std::string fragmentFile(const std::string& name) { return (shaderDir() / "fragments" / (name + ".glsl")).string(); }

// An ellipsoid phantom (1000 HU inside, -1000 outside) seen through window -> grayscale.
std::string ellipsoidScene(const std::string& extra = "", const std::string& viewExtra = "")
{
    return "mgr: 1\nnodes:\n"
           "  p: {type: image.phantom, kind: ellipsoid, size: [40, 40, 40], spacing: [1, 1, 1],"
           " ellipsoid: {radii: [12, 8, 8], value: 1000}}\n"
           "  v: {type: shader.fragment, file: " + fragmentFile("sample") + ", inputs: {volume: p.intensity}}\n"
           "  w: {type: shader.fragment, file: " + fragmentFile("window") + ", inputs: {value: v.value}, params: {center: 0, width: 2000}}\n"
           "  g: {type: shader.fragment, file: " + fragmentFile("grayscale") + ", inputs: {level: w.windowed}, params: {opacity: 0.2}}\n" +
           extra + "  view: {type: compositor.raycast, volume: p.intensity, color: g.color" + viewExtra + "}\n";
}

FrameRequest request(int size = 64)
{
    FrameRequest r;
    r.size = {size, size};
    r.background = {0, 0, 0, 1};
    return r;
}

double meanAbsDifference(const Frame& a, const Frame& b)
{
    double sum = 0;
    for (size_t i = 0; i < a.rgba.size(); ++i) sum += std::abs(a.rgba[i] - b.rgba[i]);
    return sum / a.rgba.size();
}

float pixel(const Frame& f, int x, int y, int c = 0) { return f.rgba[4 * static_cast<size_t>(y * f.size.x + x) + c]; }

}  // namespace

TEST_CASE("nodes/compositor.raycast: an ellipsoid renders where it projects, on the background")
{
    auto f = loadYaml(ellipsoidScene());
    const Frame frame = renderView(*f, "view", request());
    const ImageStats s = imageStats(frame);
    CHECK(s.spread > 0.05);  // not blank, not constant
    CHECK(pixel(frame, 32, 32) > 0.3f);
    CHECK(pixel(frame, 1, 1) == doctest::Approx(0.0f));
    // Seen from the front (-y), the x radius (12 mm) is wider than the z radius (8 mm).
    int wide = 0, tall = 0;
    for (int i = 0; i < 64; ++i) {
        wide += pixel(frame, i, 32) > 0.05f;
        tall += pixel(frame, 32, i) > 0.05f;
    }
    CHECK(wide > tall * 1.3);
}

TEST_CASE("nodes/compositor.raycast: empty-space skipping changes nothing but the time")
{
    auto on = loadYaml(ellipsoidScene());
    auto off = loadYaml(ellipsoidScene("", ", empty_space: off"));
    const Frame a = renderView(*on, "view", request());
    const Frame b = renderView(*off, "view", request());
    CHECK(meanAbsDifference(a, b) < 1e-5);
    CHECK(on->evaluate("view")->describe().find("empty-space skipping") != std::string::npos);
}

TEST_CASE("nodes/compositor.raycast: jitter is deterministic, and the step does not change brightness")
{
    auto f = loadYaml(ellipsoidScene());
    const Frame a = renderView(*f, "view", request());
    const Frame b = renderView(*f, "view", request());
    CHECK(a.rgba == b.rgba);
    auto fine = loadYaml(ellipsoidScene("", ", step: 0.125"));
    // Opacity correction: a finer step gives the same picture up to sampling noise.
    CHECK(meanAbsDifference(a, renderView(*fine, "view", request())) < 0.01);
}

TEST_CASE("nodes/compositor.raycast: depth is where rays became opaque, 1 where they missed")
{
    auto f = loadYaml(ellipsoidScene("", ", termination: 0.99"));
    const Frame frame = renderView(*f, "view", request());
    CHECK(frame.depth[32 * 64 + 32] < 1.0f);
    CHECK(frame.depth[0] == doctest::Approx(1.0f));
}

TEST_CASE("nodes/compositor.raycast: the camera may be inside the volume")
{
    auto f = loadYaml(ellipsoidScene());
    FrameRequest r = request();
    r.camera.target = glm::dvec3(0, 0, 0);
    r.camera.distance = 2.0;  // inside the ellipsoid: everything around is material
    const Frame frame = renderView(*f, "view", r);
    CHECK(imageStats(frame).mean > 0.2);
    CHECK(std::all_of(frame.rgba.begin(), frame.rgba.end(), [](float v) { return std::isfinite(v); }));
}

TEST_CASE("nodes/compositor.raycast: MIP as a composite fragment")
{
    auto f = loadYaml(ellipsoidScene("  m: {type: shader.fragment, file: " + fragmentFile("mip") +
                                     ", inputs: {level: w.windowed}}\n") +
                      "  mip: {type: compositor.raycast, volume: p.intensity, accumulated: m.result}\n");
    const Frame frame = renderView(*f, "mip", request());
    CHECK(pixel(frame, 32, 32) == doctest::Approx(1.0f).epsilon(0.01));  // 1000 HU is the top of the window
    CHECK(pixel(frame, 2, 2) == doctest::Approx(0.0f).epsilon(0.01));    // air all along: the bottom
}

TEST_CASE("nodes/compositor.raycast: a second volume on its own grid lines up by world position")
{
    TempDir dir;
    Geometry big;
    big.size = {32, 32, 32};
    big.origin = {-16, -16, -16};
    writeVolumeFile(dir / "air.nrrd", big, ScalarType::I16, [](int, int, int) { return -1000.0; });
    Geometry cube;  // a 6 mm cube of 2 mm voxels, centred at x = +8 mm
    cube.size = {3, 3, 3};
    cube.spacing = {2, 2, 2};
    cube.origin = {6, -2, -2};
    writeVolumeFile(dir / "cube.nrrd", cube, ScalarType::F32, [](int, int, int) { return 1.0; });
    writeText(dir / "s.yaml", "mgr: 1\nnodes:\n  air: {type: image.volume, file: air.nrrd}\n"
                              "  cube: {type: image.volume, file: cube.nrrd}\n"
                              "  c: {type: shader.fragment, file: " + fragmentFile("sample") + ", inputs: {volume: cube}}\n"
                              "  g: {type: shader.fragment, file: " + fragmentFile("grayscale") +
                              ", inputs: {level: c.inside}, params: {opacity: 1}}\n"
                              "  view: {type: compositor.raycast, volume: air, color: g.color, empty_space: off}\n");
    auto f = loadFile(dir / "s.yaml");
    FrameRequest r = request(96);
    r.camera.projection = Projection::Orthographic;
    const Frame frame = renderView(*f, "view", r);
    // Orthographic from the front: screen x is world x. Where is the cube's centre?
    double sumX = 0, count = 0;
    for (int y = 0; y < 96; ++y)
        for (int x = 0; x < 96; ++x)
            if (pixel(frame, x, y) > 0.5f) sumX += x, count += 1;
    REQUIRE(count > 0);
    const View v = makeView(r.camera, boundsOf(big), r.size);
    const glm::dvec4 clip = v.projection * v.view * glm::dvec4(8, 0, 0, 1);
    const double expected = (clip.x / clip.w * 0.5 + 0.5) * 96 - 0.5;
    CHECK(sumX / count == doctest::Approx(expected).epsilon(0.03));
}

namespace {

// A ball of radius 10 mm (1000 HU) in air, grey and nearly opaque, lit by phong; `clip` and
// `extra` go to the ray caster. Orthographic, 64 x 64, 100 mm away: 0.837 mm per pixel.
Frame clippedBall(const std::string& view, const std::string& planes, double azimuth = 0)
{
    auto f = loadYaml("mgr: 1\nnodes:\n"
                      "  p: {type: image.phantom, kind: ellipsoid, size: [40, 40, 40], spacing: [1, 1, 1], ellipsoid: {radii: [10, 10, 10], value: 1000}}\n"
                      "  v: {type: shader.fragment, file: " + fragmentFile("sample") + ", inputs: {volume: p.intensity}}\n"
                      "  gr: {type: shader.fragment, file: " + fragmentFile("gradient") + ", inputs: {volume: p.intensity}}\n"
                      "  w: {type: shader.fragment, file: " + fragmentFile("window") + ", inputs: {value: v.value}, params: {center: 500, width: 2000}}\n"
                      "  g: {type: shader.fragment, file: " + fragmentFile("grayscale") + ", inputs: {level: w.windowed}, params: {opacity: 0.9}}\n"
                      "  lit: {type: shader.fragment, file: " + fragmentFile("phong") + ", inputs: {color: g.color, gradient: gr.gradient}, params: {specular: 0}}\n" +
                      planes + "  view: {type: compositor.raycast, volume: p.intensity, color: lit.shaded, jitter: 0" + view + "}\n");
    FrameRequest r = request();
    r.camera.projection = Projection::Orthographic;
    r.camera.target = glm::dvec3(0.0);
    r.camera.distance = 100.0;
    r.camera.azimuth = azimuth;
    return renderView(*f, "view", r);
}

// The first and last column of the middle row that the ball covers.
std::pair<int, int> coveredColumns(const Frame& f)
{
    int first = -1, last = -1;
    for (int x = 0; x < f.size.x; ++x)
        if (f.depth[static_cast<size_t>(32 * f.size.x + x)] < 1.0f) {
            if (first < 0) first = x;
            last = x;
        }
    return {first, last};
}

const char* kPlaneAt3 = "  cut: {type: shape.plane, point: [3, 0, 0], normal: [1, 0, 0]}\n";

}  // namespace

TEST_CASE("nodes/compositor.raycast: a clip plane removes the side its normal points to, at its position")
{
    // Seen from the front (-y), +x is to the right; a pixel is 0.837 mm wide, column 32 at x = 0.
    const auto whole = coveredColumns(clippedBall("", ""));
    CHECK(whole.first == 20);  // x = -9.6 mm
    CHECK(whole.second == 43);
    const auto cut = coveredColumns(clippedBall(", clip: [cut]", kPlaneAt3));
    CHECK(cut.first == 20);
    CHECK(cut.second == 35);  // pixel 35's centre is at x = 2.9 mm, pixel 36's at 3.8 mm
    const auto flipped = coveredColumns(clippedBall(", clip: [cut]", "  cut: {type: shape.plane, point: [3, 0, 0], normal: [1, 0, 0], flip: true}\n"));
    CHECK(flipped.first == 36);
    CHECK(flipped.second == 43);
    // A crop box is six planes: keeping x in [-5, 5] leaves columns 26..37.
    const auto cropped = coveredColumns(clippedBall(", crop: {min: [-5, -50, -50], max: [5, 50, 50]}", ""));
    CHECK(cropped.first == 26);
    CHECK(cropped.second == 37);
}

TEST_CASE("nodes/compositor.raycast: a cut face is a lit cap, not the unshaded inside")
{
    // From +x, looking at the cut face at x = 3 (a disk of radius 9.5 mm) head on.
    const Frame capped = clippedBall(", clip: [cut]", kPlaneAt3, 90);
    const Frame hollow = clippedBall(", clip: [cut], cap: 0", kPlaneAt3, 90);
    // The inside has no gradient: phong leaves it its colour, 0.75, with or without a cap
    // (a face lit head on by the headlight is 0.25 + 0.75 = 1 times its colour).
    CHECK(pixel(capped, 32, 32) == doctest::Approx(0.75).epsilon(0.01));
    CHECK(pixel(hollow, 32, 32) == doctest::Approx(0.75).epsilon(0.01));
    // At the cut face's rim (radius 9.5 mm, columns 21-22 and 41-42) the inside's gradient
    // turns away from the viewer: without a cap the rim is dark, with one it is the lit face.
    for (const int x : {21, 22, 41, 42}) {
        CAPTURE(x);
        CHECK(pixel(capped, x, 32) > pixel(hollow, x, 32) + 0.15f);
    }
}
