#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>

#include "runtime/glsl/program_builder.h"
#include "runtime/model/volume.h"
#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;
namespace fs = std::filesystem;

namespace {

std::string fragmentFile(const std::string& name) { return (shaderDir() / "fragments" / (name + ".glsl")).string(); }

// The analytic pelvis (no noise) in a soft-tissue window, grey and opaque, in slice views.
std::string scene(const std::string& views)
{
    return "mgr: 1\nnodes:\n"
           "  pelvis: {type: image.phantom, kind: pelvis}\n"
           "  v: {type: shader.fragment, file: " + fragmentFile("sample") + ", inputs: {volume: pelvis.intensity}}\n"
           "  w: {type: shader.fragment, file: " + fragmentFile("window") + ", inputs: {value: v.value}, params: {center: 40, width: 400}}\n"
           "  g: {type: shader.fragment, file: " + fragmentFile("grayscale") + ", inputs: {level: w.windowed}, params: {opacity: 1.0, ramp: false}}\n" +
           views;
}

double windowed(double hu) { return std::clamp((hu - (40.0 - 200.0)) / 400.0, 0.0, 1.0); }

}  // namespace

TEST_CASE("nodes/compositor.slice_view: each pixel shows the volume's value at the world point it says")
{
    auto f = loadYaml(scene("  axial: {type: compositor.slice_view, volume: pelvis.intensity, orientation: axial, location: -10, color: g.color}\n"
                            "  coronal: {type: compositor.slice_view, volume: pelvis.intensity, orientation: coronal, color: g.color}\n"
                            "  oblique_plane: {type: shape.plane, point: [5, 0, 0], normal: [1, 1, 0.5]}\n"
                            "  oblique: {type: compositor.slice_view, volume: pelvis.intensity, plane: oblique_plane, color: g.color}\n"));
    const auto ct = f->evaluateAs<Volume>("pelvis.intensity");
    FrameRequest r;
    r.size = {96, 80};
    r.background = {0, 0, 0, 1};
    for (const char* view : {"axial", "coronal", "oblique"}) {
        CAPTURE(view);
        const auto source = f->evaluateAs<FrameSource>(view);
        const Frame frame = source->render(r);
        CHECK(imageStats(frame).spread > 0.05);
        int compared = 0;
        for (int y = 4; y < r.size.y; y += 9)
            for (int x = 3; x < r.size.x; x += 11) {
                const glm::dvec3 world = *source->worldAt({x + 0.5, y + 0.5}, r.size);
                const glm::dvec3 index = ct->geometry.worldToIndex(world);  // inside the voxel centres' box only
                if (glm::any(glm::lessThan(index, glm::dvec3(0.0))) || glm::any(glm::greaterThan(index, glm::dvec3(ct->geometry.size) - 1.0))) continue;
                const double expected = windowed(ct->sampleLinear(world));
                const float shown = frame.rgba[4 * static_cast<size_t>(y * r.size.x + x)];
                CAPTURE(x);
                CAPTURE(y);
                CHECK(shown == doctest::Approx(expected).epsilon(0.02));
                ++compared;
            }
        CHECK(compared > 20);
    }
}

TEST_CASE("nodes/compositor.slice_view: the patient planes as radiologists show them")
{
    auto f = loadYaml(scene("  axial: {type: compositor.slice_view, volume: pelvis.intensity, orientation: axial, location: 0, color: g.color}\n"
                            "  sagittal: {type: compositor.slice_view, volume: pelvis.intensity, orientation: sagittal, location: 0, color: g.color}\n"));
    const glm::ivec2 size{64, 64};
    const auto axial = f->evaluateAs<FrameSource>("axial");
    const glm::dvec3 centre = *axial->worldAt({32, 32}, size);
    const glm::dvec3 right = *axial->worldAt({48, 32}, size) - centre, down = *axial->worldAt({32, 48}, size) - centre;
    CHECK(right.x > 0);             // the patient's left to the right
    CHECK(down.y > 0);              // posterior down, anterior up
    CHECK(centre.z == doctest::Approx(0.0));
    const auto sagittal = f->evaluateAs<FrameSource>("sagittal");
    const glm::dvec3 s0 = *sagittal->worldAt({32, 32}, size);
    CHECK((*sagittal->worldAt({48, 32}, size) - s0).y > 0);  // posterior to the right: the nose points left
    CHECK((*sagittal->worldAt({32, 48}, size) - s0).z < 0);  // superior up
    // Square pixels whatever the frame's shape.
    const glm::ivec2 wide{120, 60};
    const glm::dvec3 w0 = *axial->worldAt({60, 30}, wide);
    CHECK(glm::length(*axial->worldAt({61, 30}, wide) - w0) == doctest::Approx(glm::length(*axial->worldAt({60, 31}, wide) - w0)));
}

TEST_CASE("nodes/compositor.slice_view: a slice outside the volume, or a plane and an orientation, are errors")
{
    const SceneError off = expectSceneError(scene("  axial: {type: compositor.slice_view, volume: pelvis.intensity, orientation: axial, location: 900, color: g.color}\n"));
    CHECK(off.nodeId() == "axial");
    CHECK(off.message().find("does not cross the box") != std::string::npos);
    const SceneError both = expectSceneError(scene("  p: {type: shape.plane, orientation: axial}\n"
                                                   "  axial: {type: compositor.slice_view, volume: pelvis.intensity, plane: p, orientation: axial, color: g.color}\n"));
    CHECK(both.message().find("not both") != std::string::npos);
}

TEST_CASE("nodes/compositor.slice_view: on the CT head, marked pixels show what mgr probe reads there")
{
    if (!haveSampleData()) {
        MESSAGE("skipped: run tools/fetch-data.sh");
        return;
    }
    auto f = loadYaml("mgr: 1\nnodes:\n"
                      "  ct: {type: image.volume, file: " + (fs::path(MGR_DATA_DIR) / "cranium" / "ct.nrrd").string() + "}\n"
                      "  v: {type: shader.fragment, file: " + fragmentFile("sample") + ", inputs: {volume: ct}}\n"
                      "  w: {type: shader.fragment, file: " + fragmentFile("window") + ", inputs: {value: v.value}, params: {center: 40, width: 400}}\n"
                      "  g: {type: shader.fragment, file: " + fragmentFile("grayscale") + ", inputs: {level: w.windowed}, params: {opacity: 1.0, ramp: false}}\n"
                      "  view: {type: compositor.slice_view, volume: ct, orientation: coronal, location: 110, color: g.color}\n");
    const auto ct = f->evaluateAs<Volume>("ct");
    const auto source = f->evaluateAs<FrameSource>("view");
    FrameRequest r;
    r.size = {128, 128};
    const Frame frame = source->render(r);
    int compared = 0;
    for (const glm::ivec2 p : {glm::ivec2{64, 64}, glm::ivec2{40, 70}, glm::ivec2{90, 50}, glm::ivec2{64, 100}, glm::ivec2{20, 30}}) {
        const glm::dvec3 world = *source->worldAt(glm::dvec2(p) + 0.5, r.size);
        CAPTURE(p.x);
        CAPTURE(p.y);
        CHECK(frame.rgba[4 * static_cast<size_t>(p.y * r.size.x + p.x)] == doctest::Approx(windowed(ct->sampleLinear(world))).epsilon(0.02));
        ++compared;
    }
    CHECK(compared == 5);
}
