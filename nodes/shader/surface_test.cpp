#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "nodes/compositor/surfaces.h"
#include "runtime/glsl/program_builder.h"
#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {

std::string fragmentFile(const std::string& name) { return (shaderDir() / "fragments" / (name + ".glsl")).string(); }

const std::string kPhantom =
    "  p: {type: image.phantom, kind: ellipsoid, size: [40, 32, 28], spacing: [1, 1, 1], ellipsoid: {radii: [15, 10, 8]}}\n";

Mesh triangle()
{
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    m.triangles = {{0, 1, 2}};
    m.computeNormals();
    return m;
}

}  // namespace

TEST_CASE("nodes/shader.surface: a mesh goes to the GPU once, whichever layers draw it")
{
    auto f = loadYaml("mgr: 1\nnodes:\n" + kPhantom +
                      "  m: {type: shape.mesh, labels: p.labels}\n"
                      "  c: {type: shader.fragment, file: " + fragmentFile("surface_color") + "}\n"
                      "  lit: {type: shader.fragment, file: " + fragmentFile("surface_phong") + ", inputs: {color: c.color}}\n"
                      "  a: {type: shader.surface, mesh: m, color: c.color}\n"
                      "  b: {type: shader.surface, mesh: m, color: lit.shaded, opacity: 0.4}\n");
    const auto a = f->evaluateAs<SurfaceLayer>("a");
    const auto b = f->evaluateAs<SurfaceLayer>("b");
    CHECK(a->mesh.get() == b->mesh.get());
    CHECK(a->mesh->indexCount == 3 * a->triangles);
    CHECK(a->triangles > 100);
    CHECK_FALSE(a->mesh->hasUvt);
    CHECK(a->opaque());
    CHECK_FALSE(b->opaque());
    CHECK(a->program.get() != b->program.get());  // different fragments, different programs
}

TEST_CASE("nodes/shader.surface: a medial surface carries (u, v, t), surface_uvt colours it along u")
{
    auto f = loadYaml("mgr: 1\nnodes:\n" + kPhantom +
                      "  model: {type: shape.medial, fit: {labels: p.labels, label: 1, kind: slab}}\n"
                      "  coords: {type: shader.fragment, file: " + fragmentFile("surface_uvt") + "}\n"
                      "  skin: {type: shader.surface, mesh: model.surface, color: coords.color}\n"
                      "  view: {type: compositor.surface, surfaces: [skin]}\n");
    CHECK(f->evaluateAs<SurfaceLayer>("skin")->mesh->hasUvt);
    FrameRequest r;
    r.size = {64, 64};
    r.background = {0, 0, 0, 1};
    const Frame frame = renderView(*f, "view", r);
    // Seen from the front, u runs along the ellipsoid's long axis (x): red grows from one end
    // to the other across the middle row.
    auto red = [&](int x) { return frame.rgba[4 * static_cast<size_t>(32 * 64 + x)]; };
    int first = 0, last = 63;
    while (first < 63 && frame.depth[static_cast<size_t>(32 * 64 + first)] >= 1.0f) ++first;
    while (last > 0 && frame.depth[static_cast<size_t>(32 * 64 + last)] >= 1.0f) --last;
    REQUIRE(last - first > 20);
    CHECK(std::abs(red(first + 2) - red(last - 2)) > 0.6f);
    CHECK(imageStats(frame).spread > 0.05);
}

TEST_CASE("nodes/shader.surface: a uvt fragment on a mesh without (u, v, t) is an error at the layer")
{
    const SceneError e = expectSceneError("mgr: 1\nnodes:\n" + kPhantom +
                                          "  m: {type: shape.mesh, labels: p.labels}\n"
                                          "  coords: {type: shader.fragment, file: " + fragmentFile("surface_uvt") + "}\n"
                                          "  skin: {type: shader.surface, mesh: m, color: coords.color}\n");
    CHECK(e.nodeId() == "skin");
    CHECK(e.line() == 6);
    CHECK(e.message().find("has no (u, v, t)") != std::string::npos);
    CHECK(e.message().find("'coords'") != std::string::npos);
}

TEST_CASE("nodes/shader.surface: a ray-sample fragment is refused, naming the compositors it belongs to")
{
    const SceneError e = expectSceneError("mgr: 1\nnodes:\n" + kPhantom +
                                          "  m: {type: shape.mesh, labels: p.labels}\n"
                                          "  v: {type: shader.fragment, file: " + fragmentFile("sample") + ", inputs: {volume: p.intensity}}\n"
                                          "  g: {type: shader.fragment, file: " + fragmentFile("grayscale") + ", inputs: {level: v.value}}\n"
                                          "  skin: {type: shader.surface, mesh: m, color: g.color}\n");
    CHECK(e.nodeId() == "v");
    CHECK(e.message().find("is a fetch fragment") != std::string::npos);
    CHECK(e.message().find("compositor.raycast") != std::string::npos);
}

TEST_CASE("nodes/shader.surface: meshes that cannot be drawn are named with why")
{
    CHECK_FALSE(meshProblem(triangle()).has_value());
    Mesh empty = triangle();
    empty.triangles.clear();
    CHECK(meshProblem(empty).value().find("no faces") != std::string::npos);
    Mesh nan = triangle();
    nan.positions[1].y = std::numeric_limits<float>::quiet_NaN();
    CHECK(meshProblem(nan).value().find("vertex 1 is not finite") != std::string::npos);
    Mesh past = triangle();
    past.triangles[0].z = 3;
    CHECK(meshProblem(past).value().find("names vertex 3") != std::string::npos);
    Mesh uvt = triangle();
    uvt.uvt = {{0, 0, 1}};
    CHECK(meshProblem(uvt).value().find("1 values for 3 vertices") != std::string::npos);
}

namespace {

// The pelvis's bladder filling over time (the phantom's pull field): `surface` draws the
// bladder's t = 0 mesh moved along the field (field_amount `amount`) over a hidden volume;
// `volume` ray-casts the bladder label pulled by warp_pull. Both from one camera, one box.
std::string fillingScene(double amount)
{
    return "mgr: 1\nnodes:\n"
           "  pelvis: {type: image.phantom, kind: pelvis, pelvis: {bladder_fill: 0.2, fill_to: 1.0}, displacement: {convention: pull}}\n"
           "  filling: {type: image.field, volume: pelvis.displacement}\n"
           "  pull: {type: shader.fragment, file: " + fragmentFile("warp_pull") + ", inputs: {field: filling}}\n"
           "  bladder_only: {type: transfer.label_colors, labels: pelvis.labels, opacity: 1.0, hide: [1, 2, 4, 5], colors: {\"3\": [1, 1, 0, 1]}}\n"
           "  nothing: {type: transfer.label_colors, labels: pelvis.labels, hide: [1, 2, 3, 4, 5]}\n"
           "  bladder_label: {type: shader.fragment, file: " + fragmentFile("label_color") + ", inputs: {labels: pelvis.labels, colors: bladder_only}}\n"
           "  hidden: {type: shader.fragment, file: " + fragmentFile("label_color") + ", inputs: {labels: pelvis.labels, colors: nothing}}\n"
           "  bladder_mesh: {type: shape.mesh, labels: pelvis.labels, label: 3}\n"
           "  white: {type: shader.fragment, file: " + fragmentFile("surface_color") + "}\n"
           "  moved: {type: shader.surface, mesh: bladder_mesh, color: white.color, field: filling, field_amount: " + std::to_string(amount) + "}\n"
           "  surface: {type: compositor.raycast, volume: pelvis.intensity, color: hidden.color, surfaces: [moved]}\n"
           "  volume: {type: compositor.raycast, volume: pelvis.intensity, color: bladder_label.color, position: pull.warped, step: 0.5}\n";
}

std::vector<bool> maskOf(const Frame& f)
{
    std::vector<bool> m(f.rgba.size() / 4);
    for (size_t p = 0; p < m.size(); ++p) m[p] = f.rgba[4 * p + 3] > 0.5f;
    return m;
}

double overlap(const std::vector<bool>& a, const std::vector<bool>& b)  // intersection over union
{
    int both = 0, either = 0;
    for (size_t p = 0; p < a.size(); ++p) {
        both += a[p] && b[p];
        either += a[p] || b[p];
    }
    return either ? static_cast<double>(both) / either : 0.0;
}

}  // namespace

TEST_CASE("nodes/shader.surface: with the volume's field, a surface stays on its organ as the volume deforms")
{
    auto f = loadYaml(fillingScene(1.0));
    FrameRequest r;
    r.size = {96, 96};
    r.camera.azimuth = 90;  // from the side: the bladder grows toward the front and up
    r.background = {0, 0, 0, 0};
    const auto surface = f->evaluateAs<FrameSource>("surface");
    const auto volume = f->evaluateAs<FrameSource>("volume");
    const auto still = maskOf(surface->render(r));
    r.time = 1.0;
    const auto filledVolume = maskOf(volume->render(r));
    const auto filledSurface = maskOf(surface->render(r));
    CAPTURE(overlap(still, filledVolume));
    CAPTURE(overlap(filledSurface, filledVolume));
    MESSAGE("IoU still " << overlap(still, filledVolume) << ", moved " << overlap(filledSurface, filledVolume));
    CHECK(overlap(still, filledVolume) < 0.7);        // the bladder did grow
    CHECK(overlap(filledSurface, filledVolume) > 0.9); // and the surface went with it
    // The opposite sign would take the surface the other way.
    auto wrong = loadYaml(fillingScene(-1.0));
    CHECK(overlap(maskOf(wrong->evaluateAs<FrameSource>("surface")->render(r)), filledVolume) < 0.6);
}
