#include <doctest/doctest.h>

#include <cmath>

#include "runtime/glsl/program_builder.h"
#include "runtime/render/image_compare.h"
#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {

// 40^3 labels at 1 mm from (-20, -20, -20): 2 (the preserved "bone") in a bar x in [8, 12],
// y in [-2, 2]; 1 elsewhere.
std::shared_ptr<Labels> barLabels()
{
    Geometry g;
    g.size = {40, 40, 40};
    g.origin = {-19.5, -19.5, -19.5};
    auto l = std::make_shared<Labels>();
    static_cast<Volume&>(*l) = Volume::allocate(g, ScalarType::U8);
    for (int k = 0; k < 40; ++k)
        for (int j = 0; j < 40; ++j)
            for (int i = 0; i < 40; ++i) {
                const glm::dvec3 p = g.indexToWorld({i, j, k});
                l->set(l->index(i, j, k), 0, p.x > 8 && p.x < 12 && std::abs(p.y) < 2 ? 2 : 1);
            }
    return l;
}

// The hinge at y = 15, axis +z, normal +x: the volume (at -y from it) opens to +x and -x.
const Json kSplit = {{"hinge", {0.0, 15.0, 0.0}}, {"axis", {0.0, 0.0, 1.0}}, {"normal", {1.0, 0.0, 0.0}}, {"angle", 0.5},
                     {"preserve_min", 2}, {"preserve_max", 2}};

glm::vec3 split(const glm::vec3& at, float time)
{
    ProbeCase c;
    c.inputs["labels"] = PortValuePtr(barLabels());
    c.position = at;
    c.time = time;
    return glm::vec3(runFragment("warp_split", kSplit, c));
}

bool empty(const glm::vec3& p) { return p.x > 1e8f; }

}  // namespace

TEST_CASE("fragments/warp_split: t = 0 leaves every sample, each half turns about the hinge, away from the plane")
{
    CHECK(split({3, -5, 2}, 0.0f) == glm::vec3(3, -5, 2));
    CHECK(split({-3, -5, 2}, 0.0f) == glm::vec3(-3, -5, 2));
    // At t = 1 the + side's sample at X comes from X turned back by 0.5 rad about the hinge.
    const glm::vec3 x{18, -5, 4};  // far enough from the plane that its source stays on its side
    const glm::vec3 r = x - glm::vec3(0, 15, 0);
    const glm::vec3 expected = glm::vec3(0, 15, 0) + glm::vec3(r.x * std::cos(-0.5f) - r.y * std::sin(-0.5f),
                                                                r.x * std::sin(-0.5f) + r.y * std::cos(-0.5f), r.z);
    const glm::vec3 got = split(x, 1.0f);
    CHECK(got.x == doctest::Approx(expected.x).epsilon(1e-4));
    CHECK(got.y == doctest::Approx(expected.y).epsilon(1e-4));
    CHECK(got.z == doctest::Approx(4.0));
    // The halves turn opposite ways: mirror images.
    const glm::vec3 mirrored = split({-18, -5, 4}, 1.0f);
    CHECK(mirrored.x == doctest::Approx(-got.x).epsilon(1e-4));
    CHECK(mirrored.y == doctest::Approx(got.y).epsilon(1e-4));
}

TEST_CASE("fragments/warp_split: no sample comes from across the plane, preserved labels stay, and are never copied")
{
    // Near the plane far from the hinge: its source would lie on the other side, so empty (the gap).
    CHECK(empty(split({0.5f, -15, 0}, 1.0f)));
    CHECK(empty(split({-0.5f, -15, 0}, 1.0f)));
    // On the preserved bar: in place, at any time.
    for (float t : {0.3f, 1.0f}) CHECK(split({10, 0, 3}, t) == glm::vec3(10, 0, 3));
    // A point whose source lies in the bar would copy bone into soft tissue: empty instead.
    const glm::vec3 r = glm::vec3(10, 0, 3) - glm::vec3(0, 15, 0);  // the bar, from the hinge
    const glm::vec3 turned = glm::vec3(0, 15, 0) + glm::vec3(r.x * std::cos(0.3f) - r.y * std::sin(0.3f),
                                                              r.x * std::sin(0.3f) + r.y * std::cos(0.3f), r.z);
    CHECK(empty(split(turned, 0.6f)));
    // With no preserved labels, the same point takes the bar's sample.
    ProbeCase c;
    c.inputs["labels"] = PortValuePtr(barLabels());
    c.position = turned;
    c.time = 0.6f;
    Json none = kSplit;
    none["preserve_min"] = 1;
    none["preserve_max"] = 0;
    CHECK_FALSE(empty(glm::vec3(runFragment("warp_split", none, c))));
}

TEST_CASE("fragments/warp_split: the pelvis opens like a clam shell, its bone in place")
{
    const std::string dir = (shaderDir() / "fragments").string();
    auto f = loadYaml("mgr: 1\nnodes:\n"
                      "  pelvis: {type: image.phantom, kind: pelvis}\n"
                      "  split: {type: shader.fragment, file: " + dir + "/warp_split.glsl, inputs: {labels: pelvis.labels}, "
                      "params: {hinge: [0, 110, 0], preserve_min: 2, preserve_max: 2}}\n"
                      "  v: {type: shader.fragment, file: " + dir + "/sample.glsl, inputs: {volume: pelvis.intensity}}\n"
                      "  w: {type: shader.fragment, file: " + dir + "/window.glsl, inputs: {value: v.value}, params: {center: 40, width: 400}}\n"
                      "  g: {type: shader.fragment, file: " + dir + "/grayscale.glsl, inputs: {level: w.windowed}, params: {opacity: 1.0, ramp: false}}\n"
                      "  plain: {type: compositor.slice_view, volume: pelvis.intensity, orientation: axial, location: -30, color: g.color}\n"
                      "  opened: {type: compositor.slice_view, volume: pelvis.intensity, orientation: axial, location: -30, color: g.color, "
                      "position: split.warped}\n");
    const auto labels = f->evaluateAs<Labels>("pelvis.labels");
    const auto view = f->evaluateAs<FrameSource>("opened");
    FrameRequest r;
    r.size = {128, 96};
    const Frame plain = f->evaluateAs<FrameSource>("plain")->render(r);
    CHECK(compareFrames(view->render(r), plain).meanError == 0.0);  // t = 0
    r.time = 1.0;
    const Frame opened = view->render(r);
    int bone = 0, boneSame = 0, gap = 0;
    for (int y = 0; y < r.size.y; ++y)
        for (int x = 0; x < r.size.x; ++x) {
            const glm::dvec3 world = *view->worldAt({x + 0.5, y + 0.5}, r.size);
            const size_t p = 4 * static_cast<size_t>(y * r.size.x + x);
            if (labels->sampleNearest(world) == 2) {
                ++bone;
                if (std::abs(opened.rgba[p] - plain.rgba[p]) < 1e-5) ++boneSame;
            }
            // The midline in front of the hinge: body before, empty (air) after.
            if (std::abs(world.x) < 4 && world.y < 0 && labels->sampleNearest(world) == 1 && opened.rgba[p] == 0.0f) ++gap;
        }
    CHECK(bone > 20);
    CHECK(boneSame == bone);
    CHECK(gap > 10);
    CHECK(compareFrames(opened, plain).meanError > 0.01);
}
