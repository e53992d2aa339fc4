#include <doctest/doctest.h>

#include "runtime/glsl/program_builder.h"
#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {
std::string fragmentFile(const std::string& name) { return (shaderDir() / "fragments" / (name + ".glsl")).string(); }

const std::string kScene =
    "mgr: 1\nnodes:\n"
    "  pelvis: {type: image.phantom, kind: pelvis}\n"
    "  v: {type: shader.fragment, file: " + fragmentFile("sample") + ", inputs: {volume: pelvis.intensity}}\n"
    "  w: {type: shader.fragment, file: " + fragmentFile("window") + ", inputs: {value: v.value}, params: {center: 40, width: 400}}\n"
    "  g: {type: shader.fragment, file: " + fragmentFile("grayscale") + ", inputs: {level: w.windowed}, params: {opacity: 1.0, ramp: false}}\n"
    "  faint: {type: shader.fragment, file: " + fragmentFile("grayscale") + ", inputs: {level: w.windowed}, params: {opacity: 0.05}}\n"
    "  mid: {type: shape.plane, orientation: coronal, position: 10}\n"
    "  three_d: {type: compositor.raycast, volume: pelvis.intensity, color: faint.color}\n"
    "  axial: {type: compositor.slice_view, volume: pelvis.intensity, orientation: axial, location: -5, color: g.color}\n"
    "  coronal: {type: compositor.slice_view, volume: pelvis.intensity, plane: mid, color: g.color}\n"
    "  free: {type: shape.plane, point: [0, 0, 0], normal: [1, 1, 0]}\n"
    "  oblique: {type: compositor.slice_view, volume: pelvis.intensity, plane: free, color: g.color}\n"
    "  four: {type: compositor.tiles, views: [three_d, axial, coronal, oblique], gap: 2}\n";
}  // namespace

TEST_CASE("nodes/compositor.tiles: each view in its tile, as it renders alone at the tile's size")
{
    auto f = loadYaml(kScene);
    FrameRequest r;
    r.size = {130, 90};  // tiles of 64 x 44 with a 2-pixel gap
    r.background = {0, 0, 0, 1};
    const Frame all = f->evaluateAs<FrameSource>("four")->render(r);
    FrameRequest tile = r;
    tile.size = {64, 44};
    const char* names[] = {"three_d", "axial", "coronal", "oblique"};
    for (int k = 0; k < 4; ++k) {
        CAPTURE(names[k]);
        const Frame alone = f->evaluateAs<FrameSource>(names[k])->render(tile);
        const glm::ivec2 origin((k % 2) * 66, (k / 2) * 46);
        double difference = 0;
        for (int y = 0; y < 44; ++y)
            for (int x = 0; x < 64; ++x)
                for (int c = 0; c < 3; ++c)
                    difference += std::abs(alone.rgba[4 * static_cast<size_t>(y * 64 + x) + c] -
                                           all.rgba[4 * static_cast<size_t>((origin.y + y) * 130 + origin.x + x) + c]);
        CHECK(difference / (64 * 44 * 3) < 1e-4);
        CHECK(imageStats(alone).spread > 0.02);
    }
    CHECK(all.rgba[4 * static_cast<size_t>(20 * 130 + 65)] == doctest::Approx(0.0));  // the gap is background
}

TEST_CASE("nodes/compositor.tiles: the world point and the slice a pixel belongs to are its tile's")
{
    auto f = loadYaml(kScene);
    const auto four = f->evaluateAs<FrameSource>("four");
    const auto axial = f->evaluateAs<FrameSource>("axial");
    const glm::ivec2 size{130, 90}, tile{64, 44};
    CHECK_FALSE(four->worldAt({20, 20}, size).has_value());  // the 3D view has no one point
    const glm::dvec3 inTiles = *four->worldAt({66 + 30.5, 12.5}, size), alone = *axial->worldAt({30.5, 12.5}, tile);
    CHECK(glm::length(inTiles - alone) < 1e-9);
    // Dragging: the axial slice moves its own location, the coronal one the plane it takes, the
    // oblique one (a point and a normal) nothing.
    const auto a = four->sliceAt({66 + 10, 10}, size), c = four->sliceAt({10, 46 + 10}, size), o = four->sliceAt({66 + 10, 46 + 10}, size);
    REQUIRE(a.has_value());
    CHECK(a->key == "axial.location");
    CHECK(a->value == doctest::Approx(-5.0));
    REQUIRE(c.has_value());
    CHECK(c->key == "mid.position");
    CHECK(c->value == doctest::Approx(10.0));
    CHECK(c->mmPerPixel > 0.1);
    CHECK_FALSE(o.has_value());
    CHECK_FALSE(four->sliceAt({10, 10}, size).has_value());
}
