#include <doctest/doctest.h>

#include "runtime/io/segmentation.h"
#include "runtime/io/volume_io.h"
#include "tests/support/harness.h"

using namespace mgr;
using namespace mgr::test;

TEST_CASE("nodes/image.labels: values with names and lut colors")
{
    TempDir dir;
    Geometry g;
    g.size = {4, 4, 4};
    writeVolumeFile(dir / "l.nrrd", g, ScalarType::U8, [](int i, int, int) { return i < 2 ? 0 : i - 1; });
    writeText(dir / "l.txt", "1 caudate 4001\n2 putamen 4011\n");
    std::string lut(768, '\0');
    lut[2] = static_cast<char>(255);  // label 2: red
    writeText(dir / "l.lut", lut);
    writeText(dir / "s.yaml", "mgr: 1\nnodes:\n  atlas: {type: image.labels, file: l.nrrd, table: l.txt, lut: l.lut}\n");
    auto atlas = loadFile(dir / "s.yaml")->evaluateAs<Labels>("atlas");
    const auto counts = atlas->histogram();
    REQUIRE(counts.size() == 3);
    CHECK(counts[1] == std::pair<int, std::size_t>{1, 16});
    CHECK(atlas->table.find(2)->name == "putamen");
    CHECK(atlas->table.find(2)->color == glm::vec4(1, 0, 0, 1));
    CHECK(atlas->table.find(1)->code == 4001);
}

TEST_CASE("nodes/image.labels: whole-number floats become int32, fractions are refused")
{
    TempDir dir;
    Geometry g;
    g.size = {2, 2, 2};
    writeVolumeFile(dir / "whole.nrrd", g, ScalarType::F32, [](int i, int j, int) { return i + 2 * j; });
    writeVolumeFile(dir / "frac.nrrd", g, ScalarType::F32, [](int i, int, int) { return i * 0.5; });
    writeText(dir / "s.yaml", "mgr: 1\nnodes:\n  a: {type: image.labels, file: whole.nrrd}\n  b: {type: image.labels, file: frac.nrrd}\n");
    auto f = loadFile(dir / "s.yaml");
    auto a = f->evaluateAs<Labels>("a");
    CHECK(a->scalar == ScalarType::I32);
    CHECK(a->at(3) == 3);
    CHECK_THROWS_WITH_AS(f->evaluate("b"), doctest::Contains("non-integer value 0.5"), SceneError);
}

TEST_CASE("nodes/image.labels: the AAL atlas with its names")
{
    if (!haveSampleData()) {
        MESSAGE("skipped: run tools/fetch-data.sh");
        return;
    }
    const std::string data = MGR_DATA_DIR;
    auto aal = loadYaml("mgr: 1\nnodes:\n  aal: {type: image.labels, file: " + data + "/mricron/aal.nii.gz, table: " +
                        data + "/mricron/aal.nii.txt, lut: " + data + "/mricron/aal.nii.lut}\n")
                   ->evaluateAs<Labels>("aal");
    CHECK(aal->geometry.size == glm::ivec3(181, 217, 181));
    CHECK(aal->histogram().size() == 117);  // 116 structures and background
    CHECK(aal->table.find(71)->name == "Caudate_L");
}

TEST_CASE("nodes/image.labels: a lut without a table colours the values present, named by value")
{
    TempDir dir;
    Geometry g;
    g.size = {4, 4, 4};
    writeVolumeFile(dir / "l.nrrd", g, ScalarType::U8, [](int i, int, int) { return i < 2 ? 0 : i - 1; });
    std::string lut(768, '\0');
    lut[2] = static_cast<char>(255);        // label 2: red
    lut[256 + 1] = static_cast<char>(255);  // label 1: green
    writeText(dir / "l.lut", lut);
    writeText(dir / "s.yaml", "mgr: 1\nnodes:\n  atlas: {type: image.labels, file: l.nrrd, lut: l.lut}\n");
    auto atlas = loadFile(dir / "s.yaml")->evaluateAs<Labels>("atlas");
    REQUIRE(atlas->table.entries.size() == 2);
    CHECK(atlas->table.find(2)->color == glm::vec4(1, 0, 0, 1));
    CHECK(atlas->table.find(1)->color == glm::vec4(0, 1, 0, 1));
    CHECK(atlas->table.nameOf(2) == "label 2");
    CHECK(atlas->table.nameOf(9) == "label 9");
}

TEST_CASE("nodes/image.labels: a transform moves the grid about the given center, the values stay")
{
    TempDir dir;
    Geometry g;
    g.size = {4, 3, 2};
    writeVolumeFile(dir / "l.nrrd", g, ScalarType::U8, [](int i, int j, int) { return i + 4 * j; });
    writeText(dir / "s.yaml", "mgr: 1\nnodes:\n"
                              "  a: {type: image.labels, file: l.nrrd, transform: {rotate: [0, 0, 90], translate: [10, 0, 0], center: [0, 0, 0]}}\n"
                              "  b: {type: image.labels, file: l.nrrd, transform: {translate: [0, -2, 5]}}\n");
    auto f = loadFile(dir / "s.yaml");
    auto a = f->evaluateAs<Labels>("a");
    auto b = f->evaluateAs<Labels>("b");
    // Voxel (1, 0, 0) sat at world (1, 0, 0): turned to (0, 1, 0), then moved 10 mm along x.
    CHECK(glm::length(a->geometry.indexToWorld({1, 0, 0}) - glm::dvec3(10, 1, 0)) < 1e-9);
    CHECK(glm::length(a->geometry.indexToWorld({0, 2, 0}) - glm::dvec3(8, 0, 0)) < 1e-9);
    CHECK(a->at(a->index(1, 2, 0)) == 9);
    CHECK(glm::length(b->geometry.origin - glm::dvec3(0, -2, 5)) < 1e-9);
    CHECK(b->geometry.direction == g.direction);
}

namespace {
// A 3D Slicer segmentation as Slicer writes one with overlapping segments: the first axis is
// the layer ("kinds: list domain domain domain"), segments named by Segment<N>_* keys.
// Layer 0: 'liver left' (x < 2) and 'liver right' (x >= 2); layer 1: 'tumor', a 2 x 2 x 1
// block that overlaps both.
void writeTwoLayerSegmentation(const std::filesystem::path& file, const std::string& extraKeys = "")
{
    std::string header = "NRRD0004\ntype: unsigned char\ndimension: 4\nspace: left-posterior-superior\n"
                         "sizes: 2 4 4 3\nspace directions: none (1,0,0) (0,1,0) (0,0,2)\n"
                         "kinds: list domain domain domain\nencoding: raw\nspace origin: (10,20,30)\n"
                         "Segment0_ID:=Segment_1\nSegment0_Name:=liver left\nSegment0_Color:=1 0 0\n"
                         "Segment0_Layer:=0\nSegment0_LabelValue:=1\n"
                         "Segment1_ID:=Segment_2\nSegment1_Name:=liver right\nSegment1_Color:=0 1 0\n"
                         "Segment1_Layer:=0\nSegment1_LabelValue:=2\n"
                         "Segment2_ID:=Segment_3\nSegment2_Name:=tumor\nSegment2_Color:=0 0 1\n"
                         "Segment2_Layer:=1\nSegment2_LabelValue:=1\n" +
                         extraKeys + "\n";
    std::string voxels;
    for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 4; ++i) {
                voxels += static_cast<char>(i < 2 ? 1 : 2);
                voxels += static_cast<char>(k == 1 && j >= 1 && j <= 2 && i >= 1 && i <= 2 ? 1 : 0);
            }
    writeText(file, header + voxels);
}
}  // namespace

TEST_CASE("nodes/image.labels: a two-layer Slicer segmentation: names, colours, merged values, overlaps warned, one layer alone")
{
    TempDir dir;
    writeTwoLayerSegmentation(dir / "liver.seg.nrrd");
    writeText(dir / "s.yaml", "mgr: 1\nnodes:\n  all: {type: image.labels, file: liver.seg.nrrd}\n"
                              "  tumor: {type: image.labels, file: liver.seg.nrrd, layer: 1}\n");
    auto f = loadFile(dir / "s.yaml");
    auto all = f->evaluateAs<Labels>("all");
    // The tumor's value 1 is taken by 'liver left' in layer 0: it becomes 3.
    REQUIRE(all->table.entries.size() == 3);
    CHECK(all->table.find(1)->name == "liver left");
    CHECK(all->table.find(2)->color == glm::vec4(0, 1, 0, 1));
    CHECK(all->table.find(3)->name == "tumor");
    CHECK(all->at(all->index(1, 1, 1)) == 3);  // the later layer wins
    CHECK(all->at(all->index(0, 1, 1)) == 1);
    CHECK(all->at(all->index(3, 0, 2)) == 2);
    const auto counts = all->histogram();
    REQUIRE(counts.size() == 3);
    CHECK(counts[2] == std::pair<int, std::size_t>{3, 4});
    REQUIRE(all->warnings().size() == 2);
    CHECK(all->warnings()[0].find("'liver left' (layer 0) and 'tumor' (layer 1) overlap in 2 voxels") != std::string::npos);
    CHECK(all->geometry.origin == glm::dvec3(10, 20, 30));
    CHECK(all->geometry.spacing.z == doctest::Approx(2));

    auto tumor = f->evaluateAs<Labels>("tumor");
    REQUIRE(tumor->table.entries.size() == 1);
    CHECK(tumor->table.find(1)->name == "tumor");
    CHECK(tumor->histogram().back() == std::pair<int, std::size_t>{1, 4});
    CHECK(tumor->warnings().empty());
}

TEST_CASE("nodes/image.labels: a label volume written as .seg.nrrd reads back with the same values, names and colours")
{
    if (!haveSampleData()) {
        MESSAGE("skipped: run tools/fetch-data.sh");
        return;
    }
    TempDir dir;
    const auto cranium = std::filesystem::path(MGR_DATA_DIR) / "cranium";
    writeText(dir / "s.yaml", "mgr: 1\nnodes:\n  atlas: {type: image.labels, file: " + (cranium / "labels.nrrd").string() +
                                  ", table: " + (cranium / "labels.txt").string() + "}\n");
    auto atlas = loadFile(dir / "s.yaml")->evaluateAs<Labels>("atlas");
    writeVolume(*atlas, dir / "a.seg.nrrd", segmentKeys(*atlas));
    writeText(dir / "back.yaml", "mgr: 1\nnodes:\n  back: {type: image.labels, file: a.seg.nrrd}\n");
    auto back = loadFile(dir / "back.yaml")->evaluateAs<Labels>("back");
    CHECK(back->histogram() == atlas->histogram());
    REQUIRE(back->table.entries.size() == atlas->histogram().size() - 1);  // every value but 0
    for (const auto& entry : atlas->histogram()) {
        const int value = entry.first;
        if (value == 0) continue;
        CAPTURE(value);
        REQUIRE(back->table.find(value));
        CHECK(back->table.find(value)->name == atlas->table.nameOf(value));
        const glm::vec4 a = atlas->table.colorOf(value), b = back->table.find(value)->color;
        CHECK(glm::length(a - b) < 1e-4f);
    }
    CHECK(readVolumeInfo(dir / "a.seg.nrrd").segments.size() == back->table.entries.size());
}

TEST_CASE("nodes/image.labels: segmentation errors: a bad key, a segment beyond the layers, a layer the file lacks")
{
    TempDir dir;
    writeTwoLayerSegmentation(dir / "bad.seg.nrrd", "Segment3_Name:=extra\nSegment3_Layer:=one\n");
    writeTwoLayerSegmentation(dir / "beyond.seg.nrrd", "Segment3_Name:=lost\nSegment3_Layer:=4\n");
    writeTwoLayerSegmentation(dir / "ok.seg.nrrd");
    Geometry g;
    g.size = {2, 2, 2};
    writeVolumeFile(dir / "plain.nrrd", g, ScalarType::U8, [](int i, int, int) { return i; });
    auto errorOf = [&](const std::string& node) {
        return expectSceneError("mgr: 1\nnodes:\n  seg:\n    type: image.labels\n" + node);
    };
    const SceneError bad = errorOf("    file: " + (dir / "bad.seg.nrrd").string() + "\n");
    CHECK(bad.line() == 5);
    CHECK(bad.message().find("Segment3_Layer is 'one', not a whole number") != std::string::npos);
    const SceneError beyond = errorOf("    file: " + (dir / "beyond.seg.nrrd").string() + "\n");
    CHECK(beyond.message().find("segment 'lost' is in layer 4, and") != std::string::npos);
    const SceneError layer = errorOf("    file: " + (dir / "ok.seg.nrrd").string() + "\n    layer: 2\n");
    CHECK(layer.field() == "layer");
    CHECK(layer.line() == 6);
    CHECK(layer.message().find("has 2 layers") != std::string::npos);
    const SceneError plain = errorOf("    file: " + (dir / "plain.nrrd").string() + "\n    layer: 0\n");
    CHECK(plain.field() == "layer");
    CHECK(plain.message().find("has no Segment keys") != std::string::npos);
}
