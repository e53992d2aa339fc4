#include <doctest/doctest.h>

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

TEST_CASE("nodes/image.labels: a transform moves the grid about the given center; the values stay")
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
