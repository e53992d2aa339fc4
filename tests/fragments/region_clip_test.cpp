#include <doctest/doctest.h>

#include <cmath>

#include <glm/glm.hpp>

#include "runtime/glsl/program_builder.h"
#include "runtime/model/plane.h"
#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {
const std::string kPelvis = "mgr: 1\nnodes:\n  pelvis: {type: image.phantom, kind: pelvis}\n";
constexpr int kBladder = 3, kProstate = 4, kRectum = 5;

std::shared_ptr<Plane> planeThrough(const glm::dvec3& point, const glm::dvec3& normal)
{
    auto p = std::make_shared<Plane>();
    p->point = point;
    p->normal = glm::normalize(normal);
    return p;
}

// The centre of a label's voxels, world mm.
glm::dvec3 centroid(const Labels& labels, int value)
{
    glm::dvec3 sum(0.0);
    double n = 0;
    const Geometry& g = labels.geometry;
    for (int k = 0; k < g.size.z; ++k)
        for (int j = 0; j < g.size.y; ++j)
            for (int i = 0; i < g.size.x; ++i)
                if (static_cast<int>(labels.at((static_cast<size_t>(k) * g.size.y + j) * g.size.x + i)) == value)
                    sum += g.indexToWorld({i, j, k}), ++n;
    REQUIRE(n > 0);
    return sum / n;
}
}  // namespace

TEST_CASE("fragments/region_clip: the plane cuts the listed regions only, on the side its normal points to")
{
    auto f = loadYaml(kPelvis);
    const auto labels = f->evaluateAs<Labels>("pelvis.labels");
    const Geometry& g = labels->geometry;
    // A plane through the prostate's centre, removing its left half (+x) and the bladder's.
    const glm::dvec3 c = centroid(*labels, kProstate);
    const auto plane = planeThrough(c, {1, 0, 0});
    const Json params = {{"regions", {kBladder, kProstate, 0, 0}}, {"cap", 0}};
    auto alpha = [&](const glm::dvec3& x) {
        ProbeCase p;
        p.inputs["color"] = glm::vec4(0.2f, 0.4f, 0.6f, 0.8f);
        p.inputs["labels"] = f->evaluate("pelvis.labels");
        p.inputs["plane"] = std::static_pointer_cast<const PortValue>(plane);
        p.position = glm::vec3(x);
        return runFragment("region_clip", params, p).a;
    };
    // Voxel centres of each region, 2 mm or more from the plane (nearest-voxel labels), each side.
    int checked[6][2] = {};
    for (int k = 0; k < g.size.z; k += 3)
        for (int j = 0; j < g.size.y; j += 3)
            for (int i = 0; i < g.size.x; i += 3) {
                const int value = static_cast<int>(labels->at((static_cast<size_t>(k) * g.size.y + j) * g.size.x + i));
                const glm::dvec3 x = g.indexToWorld({i, j, k});
                const double d = plane->distance(x);
                if (value == 0 || std::abs(d) < 2.0) continue;
                const int side = d > 0 ? 1 : 0;
                if (checked[value][side] >= 8) continue;
                ++checked[value][side];
                CAPTURE(value);
                CAPTURE(d);
                const bool cut = side == 1 && (value == kBladder || value == kProstate);
                CHECK(alpha(x) == doctest::Approx(cut ? 0.0f : 0.8f));
            }
    // Every region met on both sides: the body, bone, bladder, prostate and rectum.
    for (int value : {1, 2, kBladder, kProstate, kRectum})
        for (int side : {0, 1}) {
            CAPTURE(value);
            CAPTURE(side);
            CHECK(checked[value][side] == 8);
        }
}

TEST_CASE("fragments/region_clip: a kept sample of a cut region just behind the plane gets the plane's normal as its cap normal")
{
    auto f = loadYaml(kPelvis);
    const auto labels = f->evaluateAs<Labels>("pelvis.labels");
    const glm::dvec3 c = centroid(*labels, kProstate);
    const glm::dvec3 n = glm::normalize(glm::dvec3(1, 0, 0.5));
    const auto plane = planeThrough(c, n);
    auto run = [&](const glm::dvec3& x, int region, float cap) {
        ProbeCase p;
        p.inputs["color"] = glm::vec4(0.2f, 0.4f, 0.6f, 1.0f);
        p.inputs["labels"] = f->evaluate("pelvis.labels");
        p.inputs["plane"] = std::static_pointer_cast<const PortValue>(plane);
        p.inputs["cut_normal"] = glm::vec3(0.0f);
        p.position = glm::vec3(x);
        p.direction = glm::vec3(-n);  // the eye on the removed side, looking through the cut face
        return glm::vec3(runFragment("region_clip", {{"regions", {region, 0, 0, 0}}, {"cap", cap}}, p, "cap_normal"));
    };
    const glm::dvec3 behind = c - 0.5 * n;  // 0.5 mm into the kept side, inside the prostate
    const glm::vec3 capped = run(behind, kProstate, 1.0f);
    CHECK(glm::length(capped) == doctest::Approx(1.0f).epsilon(0.001));
    CHECK(glm::dot(capped, glm::vec3(n)) == doctest::Approx(1.0f).epsilon(0.001));
    CHECK(glm::length(run(behind, kProstate, 0.3f)) == 0.0f);  // the cap does not reach the plane
    CHECK(glm::length(run(behind, kBladder, 1.0f)) == 0.0f);   // the prostate is not cut: no face
    CHECK(glm::length(run(c - 3.0 * n, kProstate, 1.0f)) == 0.0f);  // deeper than the cap
}

TEST_CASE("fragments/region_clip: in the ray caster it cuts as a compositor clip does where it lists the region, and nowhere else")
{
    // Bladder (yellow) and prostate (blue) opaque, the rest hidden; a sagittal plane through
    // the prostate: a compositor clip halves both, region_clip with the prostate listed only it.
    const std::string dir = (shaderDir() / "fragments").string();
    auto f0 = loadYaml(kPelvis);
    const glm::dvec3 c = centroid(*f0->evaluateAs<Labels>("pelvis.labels"), kProstate);
    const std::string plane = "  cut: {type: shape.plane, point: [" + std::to_string(c.x) + ", " + std::to_string(c.y) + ", " +
                              std::to_string(c.z) + "], normal: [1, 0, 0]}\n";
    const std::string classify =
        "  organs: {type: transfer.label_colors, labels: pelvis.labels, opacity: 1, hide: [1, 2, 5],"
        " colors: {\"3\": [1, 1, 0, 1], \"4\": [0, 0, 1, 1]}}\n"
        "  classify: {type: shader.fragment, file: " + dir + "/label_color.glsl, inputs: {labels: pelvis.labels, colors: organs}}\n";
    auto scene = [&](const std::string& chain, const std::string& extra) {
        return kPelvis + plane + classify + chain +
               "  view: {type: compositor.raycast, volume: pelvis.intensity, color: " + (chain.empty() ? "classify.color" : "rc.clipped") +
               ", step: 0.5" + extra + "}\n";
    };
    const std::string regionChain = "  rc: {type: shader.fragment, file: " + dir + "/region_clip.glsl,"
                                    " inputs: {color: classify.color, labels: pelvis.labels, plane: cut}, params: {regions: [4, 0, 0, 0], cap: 0}}\n";
    FrameRequest r;
    r.size = {128, 128};
    r.camera.azimuth = 0;     // from the front
    r.camera.elevation = 0;
    auto whole = loadYaml(scene("", "")), clipped = loadYaml(scene("", ", clip: [cut]")), region = loadYaml(scene(regionChain, ""));
    const Frame w = renderView(*whole, "view", r), k = renderView(*clipped, "view", r), g = renderView(*region, "view", r);
    auto count = [](const Frame& frame, bool blue) {
        int n = 0;
        for (size_t p = 0; p < frame.rgba.size() / 4; ++p) {
            const float red = frame.rgba[4 * p], b = frame.rgba[4 * p + 2];
            n += blue ? (b > 0.3f && b > red + 0.2f) : (red > 0.3f && red > b + 0.2f);
        }
        return n;
    };
    const int blueWhole = count(w, true), blueClip = count(k, true), blueRegion = count(g, true);
    const int yellowWhole = count(w, false), yellowClip = count(k, false), yellowRegion = count(g, false);
    CAPTURE(blueWhole);
    CAPTURE(blueClip);
    CAPTURE(blueRegion);
    CAPTURE(yellowWhole);
    CAPTURE(yellowClip);
    CAPTURE(yellowRegion);
    REQUIRE(blueWhole > 40);
    REQUIRE(yellowWhole > 150);
    CHECK(blueClip < 0.75 * blueWhole);                   // the clip halves the prostate...
    CHECK(yellowClip < 0.8 * yellowWhole);                // ...and the bladder
    CHECK(std::abs(blueRegion - blueClip) <= blueWhole / 20);  // region_clip: the prostate as the clip cuts it
    CHECK(yellowRegion >= yellowWhole - yellowWhole / 50);     // the bladder whole (and seen where the prostate was)
    // Run only inside the prostate's box (the ray caster's regions), it gives the same picture.
    CHECK(region->evaluate("view")->describe().find("1 region boxes") != std::string::npos);
    CHECK(g.rgba == renderView(*loadYaml(scene(regionChain, ", regions: off")), "view", r).rgba);
}
