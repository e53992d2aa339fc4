#include <doctest/doctest.h>

#include "runtime/model/volume.h"
#include "tests/support/harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {
// Segments of the pelvis phantom's labels, each with its own value: the bone (2), any organ
// (2 to 5, so it covers the bone too) and the bladder (3), the last above 255.
const std::string kScene =
    "mgr: 1\nnodes:\n"
    "  pelvis: {type: image.phantom, kind: pelvis}\n"
    "  bone: {type: image.segment, source: pelvis.labels, threshold: [2, 2], label: 7, component: all}\n"
    "  organs: {type: image.segment, source: pelvis.labels, threshold: [2, 5], label: 9, component: all}\n"
    "  bladder: {type: image.segment, source: pelvis.labels, threshold: [3, 3], label: 300, component: all}\n";
}  // namespace

TEST_CASE("nodes/image.merge: every input's voxels keep their values, later maps winning, the tables joined")
{
    auto f = loadYaml(kScene + "  a: {type: image.merge, labels: [organs, bone]}\n  b: {type: image.merge, labels: [bone, organs, bladder]}\n");
    const auto source = f->evaluateAs<Labels>("pelvis.labels");
    const auto a = f->evaluateAs<Labels>("a"), b = f->evaluateAs<Labels>("b");
    REQUIRE(a->geometry.sameGrid(source->geometry));
    std::size_t seen[6] = {};
    for (std::size_t i = 0; i < source->voxelCount(); i += 31) {
        const int s = static_cast<int>(source->at(i));
        ++seen[s];
        CAPTURE(s);
        // a: organs (9) then bone (7) over them.
        CHECK(static_cast<int>(a->at(i)) == (s == 2 ? 7 : s >= 3 ? 9 : 0));
        // b: bone, then organs over it (bone lost), then the bladder (300, 16 bits) over them.
        CHECK(static_cast<int>(b->at(i)) == (s == 3 ? 300 : s >= 2 ? 9 : 0));
    }
    for (int s = 0; s <= 5; ++s) CHECK(seen[s] > 20);  // every region was looked at (the prostate: 36 voxels)
    REQUIRE(b->table.entries.size() == 3);
    CHECK(b->table.entries[0].name == "bone");
    CHECK(b->table.entries[2].value == 300);
    CHECK(b->scalar == ScalarType::U16);
    CHECK(a->scalar == ScalarType::U8);
}

TEST_CASE("nodes/image.merge: one value in two maps, or maps on two grids, are errors naming both")
{
    const SceneError same = expectSceneError(kScene + "  again: {type: image.segment, source: pelvis.labels, threshold: [4, 4], label: 7}\n"
                                                      "  m: {type: image.merge, labels: [bone, again]}\n");
    CHECK(same.nodeId() == "m");
    CHECK(same.message().find("label value 7 is in both 'bone' and 'again'") != std::string::npos);
    const SceneError grid = expectSceneError(kScene + "  ball: {type: image.phantom, kind: ellipsoid, size: [40, 40, 40]}\n"
                                                      "  m: {type: image.merge, labels: [bone, ball.labels]}\n");
    CHECK(grid.nodeId() == "m");
    CHECK(grid.message().find("'ball.labels' is not on the grid of 'bone'") != std::string::npos);
}
