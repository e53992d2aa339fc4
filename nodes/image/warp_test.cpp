#include <doctest/doctest.h>

#include <cmath>

#include "tests/support/harness.h"

using namespace mgr;
using namespace mgr::test;

TEST_CASE("nodes/image.warp: the result at x is the source at x + d(x), trilinear for the volume, nearest for the labels")
{
    auto f = loadYaml("mgr: 1\nnodes:\n"
                      "  p: {type: image.phantom, kind: ellipsoid, size: [48, 40, 32], spacing: [1.5, 1.5, 1.5], ellipsoid: {radii: [24, 16, 10], value: 900}}\n"
                      "  w: {type: image.field, wave: {over: p.intensity, amplitude: 4, wavelength: 60, spacing: 3}}\n"
                      "  patient: {type: image.warp, volume: p.intensity, labels: p.labels, field: w}\n");
    const auto source = f->evaluateAs<Volume>("p.intensity");
    const auto labels = f->evaluateAs<Labels>("p.labels");
    const auto field = f->evaluateAs<Field>("w");
    const auto warped = f->evaluateAs<Volume>("patient.volume");
    const auto warpedLabels = f->evaluateAs<Labels>("patient.labels");
    CHECK(warped->geometry.size == source->geometry.size);
    CHECK(warpedLabels->table.entries.size() == labels->table.entries.size());
    const Geometry& g = source->geometry;
    int compared = 0, moved = 0, labelsAgree = 0;
    for (int k = 2; k < g.size.z - 2; k += 3)
        for (int j = 2; j < g.size.y - 2; j += 3)
            for (int i = 2; i < g.size.x - 2; i += 3) {
                const glm::dvec3 x = g.indexToWorld({i, j, k});
                const glm::dvec3 d(field->sampleLinear(x, 0), field->sampleLinear(x, 1), field->sampleLinear(x, 2));
                const glm::dvec3 from = x + d;
                const glm::dvec3 index = glm::inverse(indexToWorld(g)) * glm::dvec4(from, 1.0);
                if (glm::any(glm::lessThan(index, glm::dvec3(0.5))) || glm::any(glm::greaterThan(index, glm::dvec3(g.size) - 1.5))) continue;
                CAPTURE(x.x);
                CAPTURE(x.y);
                CAPTURE(x.z);
                CHECK(warped->sampleNearest(x) == doctest::Approx(std::round(source->sampleLinear(from))).epsilon(0.002).scale(1.0));
                labelsAgree += warpedLabels->sampleNearest(x) == labels->sampleNearest(from);
                moved += std::abs(warped->sampleNearest(x) - source->sampleNearest(x)) > 100;
                ++compared;
            }
    CAPTURE(compared);
    CHECK(compared > 300);
    CHECK(labelsAgree >= compared - 2);  // nearest at a voxel's exact edge may round either way
    CHECK(moved > 10);                   // the warp changed the picture: the ellipsoid's edge moved
    const SceneError e = expectSceneError("mgr: 1\nnodes:\n  p: {type: image.phantom, kind: ellipsoid}\n"
                                          "  w: {type: image.field, wave: {over: p.intensity}}\n  nothing: {type: image.warp, field: w}\n");
    CHECK(e.nodeId() == "nothing");
}
