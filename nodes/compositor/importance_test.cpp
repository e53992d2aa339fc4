#include <doctest/doctest.h>

#include <cmath>
#include <functional>

#include "runtime/glsl/program_builder.h"
#include "runtime/io/volume_io.h"
#include "runtime/render/camera.h"
#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;
namespace fs = std::filesystem;

// Importance in the compositors (docs/importance.md), from the seed's checks
// (notes/3-composition.md §4, items 9-14): analytic volumes, real GL.

namespace {

constexpr int kSize = 128;

std::string fragment(const std::string& name) { return (shaderDir() / "fragments" / (name + ".glsl")).string(); }

// A 64 mm cube of faint fog (-900 HU) centred on the origin, with bright 5 mm markers (1000 HU)
// at the given points.
fs::path writeFog(const fs::path& file, const std::vector<glm::dvec3>& markers)
{
    Geometry g;
    g.size = {64, 64, 64};
    g.origin = {-31.5, -31.5, -31.5};
    return writeVolumeFile(file, g, ScalarType::I16, [&](int i, int j, int k) {
        const glm::dvec3 x = g.indexToWorld({i, j, k});
        for (const auto& m : markers)
            if (glm::all(glm::lessThanEqual(glm::abs(x - m), glm::dvec3(2.5)))) return 1000.0;
        return -900.0;
    });
}

// Labels on the same grid: 1 inside a sphere of `radius` at the origin, and 2 inside `second`.
fs::path writeSpheres(const fs::path& file, double radius, glm::dvec3 secondCentre = glm::dvec3(1e9), double secondRadius = 0)
{
    Geometry g;
    g.size = {64, 64, 64};
    g.origin = {-31.5, -31.5, -31.5};
    return writeVolumeFile(file, g, ScalarType::U8, [&](int i, int j, int k) {
        const glm::dvec3 x = g.indexToWorld({i, j, k});
        if (glm::length(x) <= radius) return 1.0;
        return glm::length(x - secondCentre) <= secondRadius ? 2.0 : 0.0;
    });
}

// The fog ray cast (window -> grayscale), with `important` and `extra` on the compositor.
std::string fogScene(const fs::path& fog, const std::string& nodes, const std::string& compositorExtra,
                     const std::string& compositor = "compositor.raycast")
{
    return "mgr: 1\nnodes:\n"
           "  fog: {type: image.volume, file: " + fog.string() + "}\n"
           "  v: {type: shader.fragment, file: " + fragment("sample") + ", inputs: {volume: fog}}\n"
           "  w: {type: shader.fragment, file: " + fragment("window") + ", inputs: {value: v.value}, params: {center: 0, width: 2000}}\n"
           "  g: {type: shader.fragment, file: " + fragment("grayscale") + ", inputs: {level: w.windowed}, params: {opacity: 0.3}}\n" +
           nodes + "  view: {type: " + compositor + ", volume: fog, color: g.color" + compositorExtra + "}\n";
}

FrameRequest request()
{
    FrameRequest r;
    r.size = {kSize, kSize};
    r.background = {0, 0, 0, 1};
    return r;
}

// Where a world point lands in the frame of `view`: x right, y down from the top row (a Frame's order).
glm::ivec2 pixelOf(SceneFixture& f, const glm::dvec3& world, const FrameRequest& r)
{
    const auto source = f.evaluateAs<FrameSource>("view");
    const View v = makeView(r.camera, source->bounds(), r.size);
    const glm::dvec4 clip = v.projection * v.view * glm::dvec4(world, 1.0);
    const glm::dvec2 ndc = glm::dvec2(clip) / clip.w;
    const glm::dvec2 window = (ndc * 0.5 + 0.5) * glm::dvec2(r.size);
    return glm::ivec2(int(window.x), r.size.y - 1 - int(window.y));
}

float luminance(const Frame& f, glm::ivec2 p)
{
    const size_t at = 4 * static_cast<size_t>(p.y * f.size.x + p.x);
    return (f.rgba[at] + f.rgba[at + 1] + f.rgba[at + 2]) / 3.0f;
}

// Pixels where `a` is darker than `plain` (by more than 0.002: the fog is faint), and their centroid.
struct Hole {
    int pixels = 0;
    glm::dvec2 centre{0.0};
};
Hole holeOf(const Frame& plain, const Frame& a)
{
    Hole h;
    for (int y = 0; y < a.size.y; ++y)
        for (int x = 0; x < a.size.x; ++x)
            if (luminance(plain, {x, y}) - luminance(a, {x, y}) > 0.002f) {
                ++h.pixels;
                h.centre += glm::dvec2(x, y);
            }
    if (h.pixels) h.centre /= h.pixels;
    return h;
}

const glm::dvec3 kInFront{5, -22, 5};   // between the sphere and the camera (at -y), inside the frustum
const glm::dvec3 kBehind{-6, 22, -6};   // behind the sphere
const glm::dvec3 kBeside{24, -22, 0};   // in front, outside the frustum
const glm::dvec3 kInside{-4, 0, 4};     // inside the sphere

std::string sphereShape(const fs::path& labels, const std::string& importance)
{
    return "  labels: {type: image.labels, file: " + labels.string() + "}\n"
           "  ball: {type: shape.mesh, labels: labels, label: 1, importance: " + importance + "}\n";
}

}  // namespace

TEST_CASE("importance: a voxel between the shape and the camera inside its frustum is culled, behind it or outside the frustum it is drawn")
{
    TempDir dir;
    const fs::path fog = writeFog(dir / "fog.nrrd", {kInFront, kBehind, kBeside, kInside});
    const fs::path labels = writeSpheres(dir / "labels.nrrd", 10);
    auto plain = loadYaml(fogScene(fog, sphereShape(labels, "{rank: 1}"), ""));
    auto culled = loadYaml(fogScene(fog, sphereShape(labels, "{rank: 1}"), ", important: [ball]"));
    auto kept = loadYaml(fogScene(fog, sphereShape(labels, "{rank: 1, interior: keep}"), ", important: [ball]"));
    const FrameRequest r = request();
    const Frame p = renderView(*plain, "view", r), c = renderView(*culled, "view", r), k = renderView(*kept, "view", r);
    for (const auto& m : {kInFront, kBehind, kBeside, kInside}) {
        CAPTURE(m.x);
        CHECK(luminance(p, pixelOf(*plain, m, r)) > 0.25f);  // every marker shows without importance
    }
    CHECK(luminance(c, pixelOf(*culled, kInFront, r)) < 0.1f);
    CHECK(luminance(c, pixelOf(*culled, kBehind, r)) > 0.25f);
    CHECK(luminance(c, pixelOf(*culled, kBeside, r)) == doctest::Approx(luminance(p, pixelOf(*plain, kBeside, r))).epsilon(0.02));
    // The default test culls the shape's interior; the flipped one keeps it.
    CHECK(luminance(c, pixelOf(*culled, kInside, r)) < 0.1f);
    CHECK(luminance(k, pixelOf(*kept, kInside, r)) > 0.25f);
    CHECK(luminance(k, pixelOf(*kept, kInFront, r)) < 0.1f);
    CHECK(culled->evaluate("view")->describe().find("1 important shape") != std::string::npos);
}

TEST_CASE("importance: compositor.slices culls the same samples as the ray caster")
{
    TempDir dir;
    const fs::path fog = writeFog(dir / "fog.nrrd", {kInFront, kBehind, kBeside});
    const fs::path labels = writeSpheres(dir / "labels.nrrd", 10);
    auto plain = loadYaml(fogScene(fog, sphereShape(labels, "{}"), ", planes: 128", "compositor.slices"));
    auto culled = loadYaml(fogScene(fog, sphereShape(labels, "{}"), ", planes: 128, important: [ball]", "compositor.slices"));
    const FrameRequest r = request();
    const Frame p = renderView(*plain, "view", r), c = renderView(*culled, "view", r);
    CHECK(luminance(p, pixelOf(*plain, kInFront, r)) > 0.25f);
    CHECK(luminance(c, pixelOf(*culled, kInFront, r)) < 0.1f);
    CHECK(luminance(c, pixelOf(*culled, kBehind, r)) > 0.25f);
    CHECK(luminance(c, pixelOf(*culled, kBeside, r)) == doctest::Approx(luminance(p, pixelOf(*plain, kBeside, r))).epsilon(0.02));
}

TEST_CASE("importance: the hole grows as the source zooms toward the centre, and narrows as it moves away")
{
    TempDir dir;
    const fs::path fog = writeFog(dir / "fog.nrrd", {});
    const fs::path labels = writeSpheres(dir / "labels.nrrd", 8);
    const FrameRequest r = request();
    auto plain = loadYaml(fogScene(fog, "", ""));
    const Frame p = renderView(*plain, "view", r);
    int last = 0;
    for (const char* zoom : {"-3", "0", "0.4", "0.8"}) {
        auto f = loadYaml(fogScene(fog, sphereShape(labels, std::string("{zoom: ") + zoom + "}"), ", important: [ball]"));
        const Hole h = holeOf(p, renderView(*f, "view", r));
        CAPTURE(zoom);
        CHECK(h.pixels > last * 1.1);
        last = h.pixels;
    }
    CHECK(last > 0);
}

TEST_CASE("importance: rank 1 is drawn whole, a rank-2 surface is culled inside rank 1's shadow, and swapping the ranks swaps them")
{
    TempDir dir;
    // A sphere at the origin and a smaller one in front of it (toward the camera at -y), off to +x.
    const fs::path labels = writeSpheres(dir / "labels.nrrd", 8, {8, -20, 0}, 6);
    auto scene = [&](int centreRank, int frontRank) {
        return "mgr: 1\nnodes:\n"
               "  labels: {type: image.labels, file: " + labels.string() + "}\n"
               "  centre: {type: shape.mesh, labels: labels, label: 1, importance: {rank: " + std::to_string(centreRank) + "}}\n"
               "  front: {type: shape.mesh, labels: labels, label: 2, importance: {rank: " + std::to_string(frontRank) + "}}\n"
               "  green: {type: shader.fragment, file: " + fragment("surface_color") + ", params: {rgba: [0, 1, 0, 1]}}\n"
               "  red: {type: shader.fragment, file: " + fragment("surface_color") + ", params: {rgba: [1, 0, 0, 1]}}\n"
               "  a: {type: shader.surface, mesh: centre, color: green.color}\n"
               "  b: {type: shader.surface, mesh: front, color: red.color}\n"
               "  view: {type: compositor.surface, surfaces: [a, b]}\n";
    };
    const FrameRequest r = request();
    auto centreFirst = loadYaml(scene(1, 2));
    auto frontFirst = loadYaml(scene(2, 1));
    const Frame c = renderView(*centreFirst, "view", r), f = renderView(*frontFirst, "view", r);
    auto rgb = [](const Frame& fr, glm::ivec2 px) {
        const size_t at = 4 * static_cast<size_t>(px.y * fr.size.x + px.x);
        return glm::vec3(fr.rgba[at], fr.rgba[at + 1], fr.rgba[at + 2]);
    };
    const glm::ivec2 overlap = pixelOf(*centreFirst, {4, -26, 0}, r);  // the front sphere's part over the centre one
    const glm::ivec2 outer = pixelOf(*centreFirst, {13, -26, 0}, r);   // its part beside it
    CHECK(rgb(c, overlap).g > 0.9f);  // rank 1 (the centre) shows through the culled front sphere
    CHECK(rgb(c, overlap).r < 0.1f);
    CHECK(rgb(c, outer).r > 0.9f);    // outside rank 1's shadow the rank-2 sphere is drawn
    CHECK(rgb(f, overlap).r > 0.9f);  // ranks swapped: the front sphere is drawn whole, in front
    // Rank 1 is never culled: the centre sphere shows wherever nothing of rank 1 is in front.
    CHECK(rgb(c, pixelOf(*centreFirst, {-4, 0, 0}, r)).g > 0.9f);
}

TEST_CASE("importance: the flashlight's hole follows and scales with the sphere, with a soft edge")
{
    TempDir dir;
    const fs::path fog = writeFog(dir / "fog.nrrd", {});
    const FrameRequest r = request();
    auto plain = loadYaml(fogScene(fog, "", ""));
    const Frame p = renderView(*plain, "view", r);
    auto hole = [&](const std::string& centre, double radius, double edge) {
        auto f = loadYaml(fogScene(fog, "  torch: {type: shape.flashlight, center: " + centre + ", radius: " + std::to_string(radius) +
                                            ", edge: " + std::to_string(edge) + "}\n",
                                   ", important: [torch]"));
        return holeOf(p, renderView(*f, "view", r));
    };
    const Hole here = hole("[0, 0, 0]", 8, 0), right = hole("[12, 0, 0]", 8, 0), wide = hole("[0, 0, 0]", 12, 0);
    CHECK(here.pixels > 50);
    CHECK(std::abs(here.centre.x - kSize / 2.0) < 3.0);
    CHECK(right.centre.x - here.centre.x > 10.0);  // +x is to the right seen from the front
    CHECK(std::abs(right.centre.y - here.centre.y) < 2.0);
    CHECK(wide.pixels > 1.8 * here.pixels);  // (12 / 8)^2 = 2.25
    // A soft edge leaves partly culled pixels at the rim, a hard one almost none.
    auto partial = [&](double edge) {
        auto f = loadYaml(fogScene(fog, "  torch: {type: shape.flashlight, center: [0, 0, 0], radius: 10, edge: " + std::to_string(edge) + "}\n",
                                   ", important: [torch]"));
        const Frame a = renderView(*f, "view", r);
        int n = 0;
        const float full = luminance(p, {kSize / 2, kSize / 2}) - luminance(a, {kSize / 2, kSize / 2});
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                const float drop = luminance(p, {x, y}) - luminance(a, {x, y});
                n += drop > 0.15f * full && drop < 0.85f * full;
            }
        return n;
    };
    CHECK(partial(5) > 1.3 * partial(0));
}

TEST_CASE("importance: a cast shadow darkens what lies behind the shapes from the light, and nothing else")
{
    TempDir dir;
    const fs::path fog = writeFog(dir / "fog.nrrd", {});
    const fs::path labels = writeSpheres(dir / "labels.nrrd", 8);
    const FrameRequest r = request();
    auto lit = loadYaml(fogScene(fog, sphereShape(labels, "{interior: keep}"), ", important: [ball]"));
    auto shadowed = loadYaml(fogScene(fog, sphereShape(labels, "{interior: keep}"), ", important: [ball], shadow: {light: [0, 0, 300], darkness: 0.8}"));
    const Frame a = renderView(*lit, "view", r), b = renderView(*shadowed, "view", r);
    // The light is above (+z): the shadow is the column under the sphere.
    const glm::ivec2 under = pixelOf(*lit, {0, 0, -20}, r);
    CHECK(luminance(b, under) < 0.9f * luminance(a, under));  // 16 of its 64 mm of fog are in the shadow, at 0.8 darkness
    for (const glm::dvec3 clear : {glm::dvec3(0, 0, 20), glm::dvec3(22, 0, -20), glm::dvec3(-22, 0, 0)}) {
        CAPTURE(clear.x);
        CAPTURE(clear.z);
        CHECK(luminance(b, pixelOf(*lit, clear, r)) == luminance(a, pixelOf(*lit, clear, r)));  // exactly
    }
}

TEST_CASE("importance: dynamic importance, the shadow moves with a surface its field moves, and the frame needs no rebuild")
{
    TempDir dir;
    const fs::path fog = writeFog(dir / "fog.nrrd", {});
    const fs::path labels = writeSpheres(dir / "labels.nrrd", 8);
    Geometry g;
    g.size = {16, 16, 16};
    g.spacing = {5, 5, 5};
    g.origin = {-37.5, -37.5, -37.5};
    Volume h = Volume::allocate(g, ScalarType::F32, 3);
    for (size_t n = 0; n < g.voxelCount(); ++n) h.set(n, 0, 10.0);  // H = (10, 0, 0) mm everywhere
    writeVolume(h, dir / "h.nrrd");
    auto f = loadYaml(fogScene(fog, sphereShape(labels, "{}") + "  h: {type: image.field, file: " + (dir / "h.nrrd").string() + "}\n"
                                         "  white: {type: shader.fragment, file: " + fragment("surface_color") + "}\n"
                                         "  skin: {type: shader.surface, mesh: ball, color: white.color, field: h, opacity: 0}\n",
                               ", important: [skin]"));
    auto plain = loadYaml(fogScene(fog, "", ""));
    FrameRequest r = request();
    const Frame p = renderView(*plain, "view", r);
    const auto source = f->evaluateAs<FrameSource>("view");
    r.time = 0;
    const Hole still = holeOf(p, source->render(r));
    r.time = 1;
    const Hole moved = holeOf(p, source->render(r));  // the same frame source: nothing rebuilt
    // The volume pulls (warp_pull): a vertex goes to x - H, so the shape moves 10 mm toward -x,
    // which is to the left seen from the front. The box is 64 mm across about 3/4 of the frame.
    const double pixelsPerMm = (pixelOf(*f, {10, 0, 0}, r).x - pixelOf(*f, {0, 0, 0}, r).x) / 10.0;
    CHECK(still.pixels > 50);
    CHECK(moved.centre.x - still.centre.x == doctest::Approx(-10.0 * pixelsPerMm).epsilon(0.25));
    CHECK(std::abs(moved.pixels - still.pixels) < 0.2 * still.pixels);
}

TEST_CASE("importance: an important shape that is not closed, a bad rank, a flashlight of radius 0 and a shadow with nothing to cast it are errors at their lines")
{
    TempDir dir;
    writeText(dir / "open.obj", "v 0 0 0\nv 10 0 0\nv 0 10 0\nf 1 2 3\n");
    const fs::path fog = writeFog(dir / "fog.nrrd", {});
    SceneError open = expectSceneError("mgr: 1\nnodes:\n  leaf: {type: shape.mesh, file: " + (dir / "open.obj").string() +
                                       ",\n    importance: {rank: 1}}\n");
    CHECK(open.nodeId() == "leaf");
    CHECK(open.line() == 4);
    CHECK(open.message().find("must be closed") != std::string::npos);
    SceneError listed = expectSceneError(fogScene(fog, "  leaf: {type: shape.mesh, file: " + (dir / "open.obj").string() + "}\n",
                                                  ",\n    important: [leaf]"));
    CHECK(listed.nodeId() == "view");
    CHECK(listed.message().find("'leaf' is not closed") != std::string::npos);
    const fs::path labels = writeSpheres(dir / "labels.nrrd", 8);
    SceneError rank = expectSceneError("mgr: 1\nnodes:\n  labels: {type: image.labels, file: " + labels.string() +
                                       "}\n  ball: {type: shape.mesh, labels: labels, importance: {rank: 0}}\n");
    CHECK(rank.nodeId() == "ball");
    CHECK(rank.line() == 4);
    SceneError half = expectSceneError("mgr: 1\nnodes:\n  labels: {type: image.labels, file: " + labels.string() +
                                       "}\n  ball: {type: shape.mesh, labels: labels, importance: {rank: 1.5}}\n");
    CHECK(half.nodeId() == "ball");
    SceneError radius = expectSceneError("mgr: 1\nnodes:\n  torch: {type: shape.flashlight, center: [0, 0, 0], radius: 0}\n");
    CHECK(radius.nodeId() == "torch");
    CHECK(radius.line() == 3);
    SceneError shadow = expectSceneError(fogScene(fog, "", ",\n    shadow: {light: [0, 0, 100]}"));
    CHECK(shadow.nodeId() == "view");
    CHECK(shadow.message().find("needs important shapes") != std::string::npos);
}

TEST_CASE("importance: an on-top contour layer is seen through an opaque surface in front of it, and only where |n . v| is small")
{
    TempDir dir;
    // A sphere at the origin (the one outlined) behind a larger one toward the camera (-y).
    const fs::path labels = writeSpheres(dir / "labels.nrrd", 8, {0, -22, 0}, 9.5);
    auto scene = [&](const std::string& onTop) {
        return "mgr: 1\nnodes:\n"
               "  labels: {type: image.labels, file: " + labels.string() + "}\n"
               "  target: {type: shape.mesh, labels: labels, label: 1}\n"
               "  wall: {type: shape.mesh, labels: labels, label: 2}\n"
               "  red: {type: shader.fragment, file: " + fragment("surface_color") + ", params: {rgba: [1, 0, 0, 1]}}\n"
               "  blank: {type: shader.fragment, file: " + fragment("surface_color") + ", params: {rgba: [0, 0, 0, 0]}}\n"
               "  outline: {type: shader.fragment, file: " + fragment("surface_contour") + ", inputs: {color: blank.color},"
               " params: {line: [0, 0, 1, 1], fill: 0, threshold: 0.3}}\n"
               "  front: {type: shader.surface, mesh: wall, color: red.color}\n"
               "  lines: {type: shader.surface, mesh: target, color: outline.outlined, on_top: " + onTop + "}\n"
               "  view: {type: compositor.surface, surfaces: [front, lines]}\n";
    };
    const FrameRequest r = request();
    auto top = loadYaml(scene("true")), hidden = loadYaml(scene("false"));
    const Frame a = renderView(*top, "view", r), b = renderView(*hidden, "view", r);
    int lineInside = 0, lineHidden = 0, lineCentre = 0;
    const glm::ivec2 centre = pixelOf(*top, {0, 0, 0}, r);
    const double radius = pixelOf(*top, {8, 0, 0}, r).x - centre.x;  // the outlined sphere's radius on screen
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const size_t at = 4 * static_cast<size_t>(y * kSize + x);
            const double rho = glm::length(glm::dvec2(x - centre.x, y - centre.y)) / radius;
            const bool blueA = a.rgba[at + 2] > 0.5f, blueB = b.rgba[at + 2] > 0.5f;
            lineInside += blueA && rho < 1.1;
            lineHidden += blueB;
            lineCentre += blueA && rho < 0.8;  // |n . v| > 0.6 there on a sphere: no line
        }
    CHECK(lineInside > 30);      // the outline shows through the red sphere in front
    CHECK(lineHidden == 0);      // drawn with the depth test it is hidden
    CHECK(lineCentre == 0);
}

TEST_CASE("importance: a shape whose surface intersects itself culls in front of the whole of it")
{
    // The seed's counting rule (item 8) must hold with self-intersections; here one mesh holds two
    // overlapping closed spheres, and the maps keep the nearest and farthest of both.
    TempDir dir;
    std::string obj;
    int base = 1;
    for (const glm::dvec3 c : {glm::dvec3(-6, 0, 0), glm::dvec3(6, 0, 0)}) {
        const int rings = 12, segments = 24;
        for (int i = 0; i <= rings; ++i)
            for (int j = 0; j < segments; ++j) {
                const double theta = 3.14159265358979 * i / rings, phi = 2 * 3.14159265358979 * j / segments;
                const glm::dvec3 p = c + 9.0 * glm::dvec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
                obj += "v " + std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + "\n";
            }
        auto at = [&](int i, int j) { return base + i * segments + (j % segments); };
        for (int i = 0; i < rings; ++i)
            for (int j = 0; j < segments; ++j) {
                obj += "f " + std::to_string(at(i, j)) + " " + std::to_string(at(i + 1, j)) + " " + std::to_string(at(i + 1, j + 1)) + "\n";
                obj += "f " + std::to_string(at(i, j)) + " " + std::to_string(at(i + 1, j + 1)) + " " + std::to_string(at(i, j + 1)) + "\n";
            }
        base += (rings + 1) * segments;
    }
    writeText(dir / "pair.obj", obj);
    const glm::dvec3 frontLeft{-8, -22, 2}, frontMiddle{0, -22, -2}, frontRight{8, -22, 2}, beside{30, -22, 0};
    const fs::path fog = writeFog(dir / "fog.nrrd", {frontLeft, frontMiddle, frontRight, beside});
    const std::string shape = "  pair: {type: shape.mesh, file: " + (dir / "pair.obj").string() + ", close_holes: true, importance: {}}\n";
    auto plain = loadYaml(fogScene(fog, shape, ""));
    auto culled = loadYaml(fogScene(fog, shape, ", important: [pair]"));
    const FrameRequest r = request();
    const Frame p = renderView(*plain, "view", r), c = renderView(*culled, "view", r);
    for (const auto& m : {frontLeft, frontMiddle, frontRight}) {
        CAPTURE(m.x);
        CHECK(luminance(p, pixelOf(*plain, m, r)) > 0.25f);
        CHECK(luminance(c, pixelOf(*culled, m, r)) < 0.1f);
    }
    CHECK(luminance(c, pixelOf(*culled, beside, r)) == doctest::Approx(luminance(p, pixelOf(*plain, beside, r))).epsilon(0.02));
}

TEST_CASE("importance: mgr glsl shows the importance switches the render compiles with")
{
    // pelvis_importance draws each organ twice (tint and outline) and needs no data: two shapes.
    const CommandResult r = runMgr("glsl " + (fs::path(MGR_SOURCE_DIR) / "scenes" / "pelvis_importance.yaml").string());
    REQUIRE(r.code == 0);
    CHECK(r.out.find("#define MGR_IMPORTANCE 2\n") != std::string::npos);
    CHECK(r.out.find("#define MGR_FLASHLIGHTS 0\n") != std::string::npos);
    auto f = loadFile(fs::path(MGR_SOURCE_DIR) / "scenes" / "pelvis_importance.yaml");
    CHECK(f->evaluate("view")->describe().find("2 important shapes, a cast shadow") != std::string::npos);
    CHECK(f->evaluate("slices")->describe().find("2 important shapes") != std::string::npos);
}

TEST_CASE("importance: a camera inside the volume culls what lies toward the shape, and nothing when it looks away")
{
    TempDir dir;
    const fs::path fog = writeFog(dir / "fog.nrrd", {});
    const fs::path labels = writeSpheres(dir / "labels.nrrd", 6);
    auto plain = loadYaml(fogScene(fog, "", ""));
    auto important = loadYaml(fogScene(fog, sphereShape(labels, "{rank: 1}"), ", important: [ball]"));
    // An endoscope 20 mm in front of the ball (at -y), looking at it, then away from it.
    FrameRequest toward = request(), away = request();
    toward.camera.fov = away.camera.fov = 60;
    toward.camera.pose = makePose({0, -20, 0}, {0, 1, 0}, {0, 0, 1});
    away.camera.pose = makePose({0, -20, 0}, {0, -1, 0}, {0, 0, 1});
    const Hole seen = holeOf(renderView(*plain, "view", toward), renderView(*important, "view", toward));
    CHECK(seen.pixels > 200);  // the fog in front of the ball, round the view's centre
    CHECK(std::abs(seen.centre.x - kSize / 2.0) < 4);
    CHECK(std::abs(seen.centre.y - kSize / 2.0) < 4);
    // Looking away, the shadow (which reaches past the eye) holds nothing the camera sees.
    const Hole behind = holeOf(renderView(*plain, "view", away), renderView(*important, "view", away));
    CHECK(behind.pixels == 0);
}
