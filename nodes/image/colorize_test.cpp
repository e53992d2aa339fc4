#include <doctest/doctest.h>

#include <cmath>

#include "tests/support/harness.h"

using namespace mgr;
using namespace mgr::test;

TEST_CASE("nodes/image.colorize: the windowed grey times each label's colour mixed toward white, unlabelled voxels grey")
{
    auto f = loadYaml("mgr: 1\nnodes:\n"
                      "  p: {type: image.phantom, kind: ellipsoid, size: [32, 24, 16], spacing: [2, 2, 2], ellipsoid: {radii: [20, 12, 8], value: 300}}\n"
                      "  atlas: {type: image.colorize, volume: p.intensity, labels: p.labels, window: {center: -350, width: 1300}, strength: 0.5}\n"
                      "  plain: {type: image.colorize, volume: p.intensity, window: {center: -350, width: 1300}}\n");
    const auto rgb = f->evaluateAs<Volume>("atlas");
    const auto plain = f->evaluateAs<Volume>("plain");
    const auto labels = f->evaluateAs<Labels>("p.labels");
    CHECK(rgb->components == 3);
    CHECK(rgb->scalar == ScalarType::U8);
    const glm::vec3 colour = labels->table.colorOf(1);
    REQUIRE(glm::length(colour - glm::vec3(1.0f)) > 0.1f);  // a colour, not white
    // The centre: 300 HU in the window [-1000, 300] is white, times the half-mixed colour.
    const glm::dvec3 centre(0.0);
    for (int ch = 0; ch < 3; ++ch) {
        CAPTURE(ch);
        CHECK(rgb->sampleNearest(centre, ch) == doctest::Approx(std::round(255.0 * (0.5 + 0.5 * colour[ch]))).epsilon(0.01));
        CHECK(plain->sampleNearest(centre, ch) == doctest::Approx(255.0));
    }
    // Air outside: label 0, black (-1000 HU is the window's bottom) in every channel.
    const glm::dvec3 corner = rgb->geometry.indexToWorld({0, 0, 0});
    for (int ch = 0; ch < 3; ++ch) CHECK(rgb->sampleNearest(corner, ch) == 0.0);
    const SceneError e = expectSceneError("mgr: 1\nnodes:\n  p: {type: image.phantom, kind: ellipsoid}\n"
                                          "  w: {type: image.field, wave: {over: p.intensity}}\n"
                                          "  g: {type: image.gradient, source: p.intensity}\n"
                                          "  c:\n    type: image.colorize\n    volume: g\n");
    CHECK(e.nodeId() == "c");
    CHECK(std::string(e.what()).find("3-component") != std::string::npos);
}
