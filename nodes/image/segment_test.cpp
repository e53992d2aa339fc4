#include <doctest/doctest.h>

#include <cmath>

#include "tests/support/harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {
// Two balls of 400 HU (radius 4 and 2 voxels) in -1000 HU air, with one bright speck.
struct Balls {
    TempDir dir;
    Balls()
    {
        Geometry g;
        g.size = {32, 16, 16};
        writeVolumeFile(dir / "ct.nrrd", g, ScalarType::I16, [](int i, int j, int k) {
            const double big = std::hypot(i - 8, j - 8, k - 8), small = std::hypot(i - 24, j - 8, k - 8);
            if (i == 30 && j == 1 && k == 1) return 400.0;  // speck
            return big <= 4 || small <= 2 ? 400.0 : -1000.0;
        });
    }
    std::shared_ptr<const Labels> segment(const std::string& params)
    {
        writeText(dir / "s.yaml", "mgr: 1\nnodes:\n  ct: {type: image.volume, file: ct.nrrd}\n"
                                  "  seg: {type: image.segment, source: ct, threshold: [0, 1000]" + params + "}\n");
        return loadFile(dir / "s.yaml")->evaluateAs<Labels>("seg");
    }
};

std::size_t inside(const Labels& l)
{
    std::size_t n = 0;
    for (std::size_t i = 0; i < l.voxelCount(); ++i) n += l.at(i) != 0;
    return n;
}
}  // namespace

TEST_CASE("nodes/image.segment: threshold keeps every component")
{
    Balls b;
    auto all = b.segment("");
    CHECK(inside(*all) == 257 + 33 + 1);  // voxel balls of radius 4 and 2, and the speck
    CHECK(all->table.entries.at(0).name == "seg");
}

TEST_CASE("nodes/image.segment: the largest component, and the one at a seed")
{
    Balls b;
    CHECK(inside(*b.segment(", component: largest")) == 257);
    auto small = b.segment(", component: {seed: [24, 8, 8]}, label: 7, name: small ball, color: [1, 0, 0]");
    CHECK(inside(*small) == 33);
    CHECK(small->sampleNearest({24, 8, 8}) == 7);
    CHECK(small->table.find(7)->name == "small ball");
    CHECK(small->table.find(7)->color == glm::vec4(1, 0, 0, 1));
}

TEST_CASE("nodes/image.segment: opening removes the speck and the small ball's rim")
{
    Balls b;
    auto opened = b.segment(", open: 1");
    CHECK(opened->sampleNearest({30, 1, 1}) == 0);
    CHECK(opened->sampleNearest({8, 8, 8}) == 1);
    CHECK(inside(*opened) < 257 + 33);
}

TEST_CASE("nodes/image.segment: closing fills a hole")
{
    TempDir dir;
    Geometry g;
    g.size = {16, 16, 16};
    writeVolumeFile(dir / "ct.nrrd", g, ScalarType::I16, [](int i, int j, int k) {
        const double r = std::hypot(i - 8, j - 8, k - 8);
        return r <= 5 && !(i == 8 && j == 8 && k == 8) ? 400.0 : -1000.0;  // a one-voxel hole at the centre
    });
    writeText(dir / "s.yaml", "mgr: 1\nnodes:\n  ct: {type: image.volume, file: ct.nrrd}\n"
                              "  seg: {type: image.segment, source: ct, threshold: [0, 1000], close: 1}\n");
    CHECK(loadFile(dir / "s.yaml")->evaluateAs<Labels>("seg")->sampleNearest({8, 8, 8}) == 1);
}

TEST_CASE("nodes/image.segment: a seed outside the thresholded region is an error at its line")
{
    Balls b;
    try {
        b.segment(", component: {seed: [16, 8, 8]}");
        FAIL("no error");
    } catch (const SceneError& e) {
        CHECK(e.nodeId() == "seg");
        CHECK(e.field() == "component.seed");
        CHECK(e.message().find("not inside the thresholded region") != std::string::npos);
    }
}

TEST_CASE("nodes/image.segment: within a half-space or a box (one hemisphere of a bilateral label)")
{
    Balls b;
    const std::size_t all = inside(*b.segment(""));
    const std::size_t bigBall = inside(*b.segment(", component: largest"));
    // x >= 16: the small ball and the speck only.
    const auto right = b.segment(", within: {half_space: {point: [16, 0, 0], normal: [1, 0, 0]}}");
    CHECK(inside(*right) == all - bigBall);
    CHECK(right->at(right->index(8, 8, 8)) == 0);
    CHECK(right->at(right->index(24, 8, 8)) != 0);
    // The box round the big ball.
    CHECK(inside(*b.segment(", within: {box: {min: [0, 0, 0], max: [15, 15, 15]}}")) == bigBall);
    // Both: nothing is in the box and beyond x = 16.
    CHECK(inside(*b.segment(", within: {box: {min: [0, 0, 0], max: [15, 15, 15]}, half_space: {point: [16, 0, 0], normal: [1, 0, 0]}}")) == 0);
    writeText(b.dir / "bad.yaml", "mgr: 1\nnodes:\n  ct: {type: image.volume, file: ct.nrrd}\n"
                                  "  seg: {type: image.segment, source: ct, threshold: [0, 1000],\n"
                                  "        within: {half_space: {normal: [0, 0, 0]}}}\n");
    const SceneError e = expectSceneErrorInFile(b.dir / "bad.yaml");
    CHECK(e.nodeId() == "seg");
    CHECK(e.message().find("normal that is not zero") != std::string::npos);
}
