#include <doctest/doctest.h>

#include <algorithm>

#include "runtime/glsl/program_builder.h"
#include "runtime/io/mesh_io.h"
#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {

std::string fragmentFile(const std::string& name) { return (shaderDir() / "fragments" / (name + ".glsl")).string(); }

// A ball of `radius` mm at `center` on a 48 mm grid, as a marching-cubes mesh, coloured `rgb`
// without shading, as layer `id` with `opacity`.
std::string ball(const std::string& id, const std::string& center, double radius, const std::string& rgb, double opacity,
                 const std::string& grid = "[0, 0, 0]")
{
    const std::string r = std::to_string(radius);
    return "  " + id + "_p: {type: image.phantom, kind: ellipsoid, size: [48, 48, 48], spacing: [1, 1, 1], center: " + grid + ","
           " ellipsoid: {center: " + center + ", radii: [" + r + ", " + r + ", " + r + "]}}\n"
           "  " + id + "_mesh: {type: shape.mesh, labels: " + id + "_p.labels}\n"
           "  " + id + "_color: {type: shader.fragment, file: " + fragmentFile("surface_color") + ", params: {rgba: " + rgb + "}}\n"
           "  " + id + ": {type: shader.surface, mesh: " + id + "_mesh, color: " + id + "_color.color, opacity: " + std::to_string(opacity) + "}\n";
}

const char* kRed = "[1, 0, 0, 1]";
const char* kBlue = "[0, 0, 1, 1]";

// A red ball and a blue shell (a larger ball around the origin); the camera looks at the origin
// from -y (azimuth 0), so a ball at y = -16 lies in front of the shell.
Frame shellScene(double shellOpacity, double ballOpacity, const std::string& ballCenter, int peels = 4)
{
    auto f = loadYaml("mgr: 1\nnodes:\n" + ball("shell", "[0, 0, 0]", 12, kBlue, shellOpacity) +
                      ball("ball", ballCenter, 5, kRed, ballOpacity) +
                      "  view: {type: compositor.surface, surfaces: [shell, ball], peels: " + std::to_string(peels) + "}\n");
    FrameRequest r;
    r.size = {64, 64};
    r.background = {0, 0, 0, 1};
    r.camera.target = glm::dvec3(0.0);
    r.camera.distance = 150.0;
    return renderView(*f, "view", r);
}

glm::vec4 centre(const Frame& f)
{
    const size_t at = 4 * static_cast<size_t>(32 * f.size.x + 32);
    return {f.rgba[at], f.rgba[at + 1], f.rgba[at + 2], f.rgba[at + 3]};
}

}  // namespace

TEST_CASE("nodes/compositor.surface: a ball inside an opaque shell is hidden")
{
    const glm::vec4 c = centre(shellScene(1.0, 1.0, "[0, 0, 0]"));
    CHECK(c.b == doctest::Approx(1.0).epsilon(0.01));
    CHECK(c.r == doctest::Approx(0.0).epsilon(0.01));
}

TEST_CASE("nodes/compositor.surface: behind a translucent shell a ball is tinted, in front of it it covers")
{
    const glm::vec4 behind = centre(shellScene(0.5, 1.0, "[0, 0, 0]"));
    CHECK(behind.b == doctest::Approx(0.5).epsilon(0.02));  // the shell's front face over ...
    CHECK(behind.r == doctest::Approx(0.5).epsilon(0.02));  // ... the opaque ball
    const glm::vec4 front = centre(shellScene(0.5, 1.0, "[0, -16, 0]"));
    CHECK(front.r == doctest::Approx(1.0).epsilon(0.01));
    CHECK(front.b == doctest::Approx(0.0).epsilon(0.01));
}

TEST_CASE("nodes/compositor.surface: translucent layers composite front to back in depth order")
{
    // Shell front (blue .5), ball front (red .5), ball back (red .5), shell back (blue .5).
    const glm::vec4 c = centre(shellScene(0.5, 0.5, "[0, 0, 0]"));
    CHECK(c.b == doctest::Approx(0.5 + 0.0625).epsilon(0.02));
    CHECK(c.r == doctest::Approx(0.25 + 0.125).epsilon(0.02));
    // Two peels keep the two nearest layers only.
    const glm::vec4 two = centre(shellScene(0.5, 0.5, "[0, 0, 0]", 2));
    CHECK(two.b == doctest::Approx(0.5).epsilon(0.02));
    CHECK(two.r == doctest::Approx(0.25).epsilon(0.02));
    // Nothing at the corner: the background.
    const Frame f = shellScene(0.5, 0.5, "[0, 0, 0]");
    CHECK(f.rgba[0] == doctest::Approx(0.0));
    CHECK(f.depth[0] == doctest::Approx(1.0));
    CHECK(f.depth[32 * 64 + 32] < 1.0f);
}

namespace {

// The shell and ball layers drawn with an ellipsoid volume (grey, translucent) by the ray caster.
Frame withVolume(const std::string& layers, const std::string& surfaces, const std::string& compositor = "raycast")
{
    auto f = loadYaml("mgr: 1\nnodes:\n" + layers +
                      "  p: {type: image.phantom, kind: ellipsoid, size: [48, 48, 48], spacing: [1, 1, 1], ellipsoid: {radii: [8, 8, 8], value: 1000}}\n"
                      "  v: {type: shader.fragment, file: " + fragmentFile("sample") + ", inputs: {volume: p.intensity}}\n"
                      "  w: {type: shader.fragment, file: " + fragmentFile("window") + ", inputs: {value: v.value}, params: {center: 0, width: 2000}}\n"
                      "  g: {type: shader.fragment, file: " + fragmentFile("grayscale") + ", inputs: {level: w.windowed}, params: {opacity: 0.05}}\n"
                      "  view: {type: compositor." + compositor + ", volume: p.intensity, color: g.color" +
                      (compositor == "raycast" ? ", jitter: 0" : ", planes: 400") + surfaces + "}\n");
    FrameRequest r;
    r.size = {64, 64};
    r.background = {0, 0, 0, 0};  // transparent: the frame's alpha is what was composited
    r.camera.target = glm::dvec3(0.0);
    r.camera.distance = 150.0;
    return renderView(*f, "view", r);
}

}  // namespace

TEST_CASE("nodes/compositor.raycast: an opaque surface in front hides the volume, inside it the volume tints it")
{
    const glm::vec4 volume = centre(withVolume("", ""));
    REQUIRE(volume.g > 0.2f);  // grey: the volume alone
    const glm::vec4 front = centre(withVolume(ball("ball", "[0, -16, 0]", 5, kRed, 1.0), ", surfaces: [ball]"));
    CHECK(front.r == doctest::Approx(1.0).epsilon(0.01));
    CHECK(front.g == doctest::Approx(0.0).epsilon(0.01));
    // Inside the volume: the grey in front of the ball's surface lies over its red; the grey
    // behind it is cut off, so there is less grey than in the volume alone.
    const glm::vec4 inside = centre(withVolume(ball("ball", "[0, 0, 0]", 4, kRed, 1.0), ", surfaces: [ball]"));
    CHECK(inside.g > 0.05f);
    CHECK(inside.g < volume.g);
    CHECK(inside.r > inside.g + 0.2f);
}

TEST_CASE("nodes/compositor.raycast: a translucent layer in front lies over the volume, one behind it under")
{
    const glm::vec4 volume = centre(withVolume("", ""));
    // A blue ball of radius 20 around the volume: its front face is in front of every sample,
    // its back face behind every one.
    const glm::vec4 around = centre(withVolume(ball("shell", "[0, 0, 0]", 20, kBlue, 0.5), ", surfaces: [shell]"));
    const glm::vec3 expected = 0.5f * glm::vec3(0, 0, 1) + 0.5f * (glm::vec3(volume) + (1.0f - volume.a) * 0.5f * glm::vec3(0, 0, 1));
    CHECK(around.r == doctest::Approx(expected.r).epsilon(0.02));
    CHECK(around.g == doctest::Approx(expected.g).epsilon(0.02));
    CHECK(around.b == doctest::Approx(expected.b).epsilon(0.02));
}

TEST_CASE("nodes/compositor.slices: surfaces merge plane by plane as the ray caster merges them")
{
    const glm::vec4 volume = centre(withVolume("", "", "slices"));
    REQUIRE(volume.g > 0.2f);
    const glm::vec4 around = centre(withVolume(ball("shell", "[0, 0, 0]", 20, kBlue, 0.5), ", surfaces: [shell]", "slices"));
    const glm::vec3 expected = 0.5f * glm::vec3(0, 0, 1) + 0.5f * (glm::vec3(volume) + (1.0f - volume.a) * 0.5f * glm::vec3(0, 0, 1));
    CHECK(around.r == doctest::Approx(expected.r).epsilon(0.02));
    CHECK(around.b == doctest::Approx(expected.b).epsilon(0.02));
    const glm::vec4 front = centre(withVolume(ball("ball", "[0, -16, 0]", 5, kRed, 1.0), ", surfaces: [ball]", "slices"));
    CHECK(front.r == doctest::Approx(1.0).epsilon(0.01));
    CHECK(front.g == doctest::Approx(0.0).epsilon(0.01));
    const glm::vec4 inside = centre(withVolume(ball("ball", "[0, 0, 0]", 4, kRed, 1.0), ", surfaces: [ball]", "slices"));
    CHECK(inside.g > 0.05f);
    CHECK(inside.g < volume.g);
    // Where the rays miss the volume's box the surfaces are merged too: a ball beside the box
    // (x 25..35 mm; the box ends at 24) is drawn in full.
    for (const char* compositor : {"slices", "raycast"}) {
        const Frame beside = withVolume(ball("ball", "[30, 0, 0]", 5, kRed, 1.0, "[30, 0, 0]"), ", surfaces: [ball]", compositor);
        int red = 0;
        for (size_t i = 0; i < beside.rgba.size(); i += 4) red += beside.rgba[i] > 0.9f && beside.rgba[i + 1] < 0.1f;
        CAPTURE(compositor);
        CHECK(red > 20);
    }
}

TEST_CASE("nodes/compositor.surface: a clip plane cuts surfaces as it cuts the volume, in every compositor")
{
    // Keep x <= 0: the right half of each picture goes (seen from the front, +x is right).
    auto rightmost = [](const Frame& f) {
        int last = -1;
        for (int x = 0; x < f.size.x; ++x)
            if (f.depth[static_cast<size_t>(32 * f.size.x + x)] < 1.0f || f.rgba[4 * static_cast<size_t>(32 * f.size.x + x)] > 0.05f) last = x;
        return last;
    };
    const std::string cut = "  cut: {type: shape.plane, point: [0, 0, 0], normal: [1, 0, 0]}\n";
    auto f = loadYaml("mgr: 1\nnodes:\n" + ball("ball", "[0, 0, 0]", 10, kRed, 1.0) + cut +
                      "  whole: {type: compositor.surface, surfaces: [ball]}\n"
                      "  halved: {type: compositor.surface, surfaces: [ball], clip: [cut]}\n");
    FrameRequest r;
    r.size = {64, 64};
    r.camera.target = glm::dvec3(0.0);
    r.camera.distance = 150.0;
    const int whole = rightmost(renderView(*f, "whole", r));
    const int halved = rightmost(renderView(*f, "halved", r));
    CHECK(whole >= 38);  // 10 mm is 8 pixels here
    CHECK(halved >= 31);
    CHECK(halved <= 33);  // column 32 is x = 0
    for (const char* compositor : {"raycast", "slices"}) {
        CAPTURE(compositor);
        const Frame cutAll = withVolume(ball("ball", "[0, 0, 0]", 4, kRed, 1.0) + cut, ", surfaces: [ball], clip: [cut]", compositor);
        CHECK(rightmost(cutAll) <= 33);
        CHECK(rightmost(withVolume(ball("ball", "[0, 0, 0]", 4, kRed, 1.0), ", surfaces: [ball]", compositor)) > 36);
    }
}

namespace {
// 64 x 64 pixels, looking at the origin from +x, 150 mm away; the centre pixel is kMid.
FrameRequest fromPlusX()
{
    FrameRequest r;
    r.size = {64, 64};
    r.camera.target = glm::dvec3(0.0);
    r.camera.distance = 150.0;
    r.camera.azimuth = 90;
    return r;
}
constexpr size_t kMid = 32 * 64 + 32;
}  // namespace

TEST_CASE("nodes/compositor.surface: a closed surface cut by a clip is capped at the cut, not hollow")
{
    // From +x, a ball of radius 10 cut at x = 3 (x > 3 removed): the centre pixel is the cap,
    // at the depth of the plane x = 3 -- where a ball 7 mm further back, uncut, has its front.
    const std::string cut = "  cut: {type: shape.plane, point: [3, 0, 0], normal: [1, 0, 0]}\n";
    auto f = loadYaml("mgr: 1\nnodes:\n" + ball("ball", "[0, 0, 0]", 10, kRed, 1.0) + ball("back", "[-7, 0, 0]", 10, kBlue, 1.0) + cut +
                      "  capped: {type: compositor.surface, surfaces: [ball], clip: [cut]}\n"
                      "  whole: {type: compositor.surface, surfaces: [back]}\n");
    const FrameRequest r = fromPlusX();
    const Frame capped = renderView(*f, "capped", r), whole = renderView(*f, "whole", r);
    CHECK(capped.depth[kMid] == doctest::Approx(whole.depth[kMid]).epsilon(5e-6));  // the inside would be 5e-5 deeper
    CHECK(capped.rgba[4 * kMid] > 0.9f);  // the cap is the ball's red, lit
}

TEST_CASE("nodes/compositor.surface: an open surface is capped once close_holes closes it, and not before")
{
    // The ball of the test above with its bottom (z < -6) cut away: a bowl, open below, written
    // to a file. Cut at x = 3 and seen from +x, the centre pixel is the cap only when closed.
    auto source = loadYaml("mgr: 1\nnodes:\n" + ball("ball", "[0, 0, 0]", 10, kRed, 1.0));
    Mesh bowl = *source->evaluateAs<Mesh>("ball_mesh");
    std::vector<glm::uvec3> kept;
    for (const auto& t : bowl.triangles)
        if (std::min({bowl.positions[t.x].z, bowl.positions[t.y].z, bowl.positions[t.z].z}) > -6.0f) kept.push_back(t);
    REQUIRE(kept.size() < bowl.triangles.size());
    bowl.triangles = kept;
    TempDir dir;
    writeMesh(bowl, dir / "bowl.ply");
    const std::string paint = "  paint: {type: shader.fragment, file: " + fragmentFile("surface_color") + ", params: {rgba: " + kRed + "}}\n";
    auto f = loadYaml("mgr: 1\nnodes:\n" + ball("back", "[-7, 0, 0]", 10, kBlue, 1.0) + paint +
                      "  cut: {type: shape.plane, point: [3, 0, 0], normal: [1, 0, 0]}\n"
                      "  open_mesh: {type: shape.mesh, file: " + (dir / "bowl.ply").string() + "}\n"
                      "  shut_mesh: {type: shape.mesh, file: " + (dir / "bowl.ply").string() + ", close_holes: true}\n"
                      "  open: {type: shader.surface, mesh: open_mesh, color: paint.color}\n"
                      "  shut: {type: shader.surface, mesh: shut_mesh, color: paint.color}\n"
                      "  open_view: {type: compositor.surface, surfaces: [open], clip: [cut]}\n"
                      "  shut_view: {type: compositor.surface, surfaces: [shut], clip: [cut]}\n"
                      "  whole: {type: compositor.surface, surfaces: [back]}\n");
    const FrameRequest r = fromPlusX();
    const Frame shut = renderView(*f, "shut_view", r), open = renderView(*f, "open_view", r), whole = renderView(*f, "whole", r);
    // Window depths 150 mm away: the cut (x = 3) is at 0.99986, the bowl's inside (x = -10) at 0.99992.
    CHECK(shut.depth[kMid] == doctest::Approx(whole.depth[kMid]).epsilon(5e-6));
    CHECK(open.depth[kMid] > whole.depth[kMid] + 2e-5f);  // the bowl's inside, behind the cut
}
