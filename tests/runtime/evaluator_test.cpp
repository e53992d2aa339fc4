#include <doctest/doctest.h>

#include <thread>

#include "runtime/base/hash.h"
#include "tests/support/harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {
struct Chain {
    TempDir dir;
    std::filesystem::path scene;

    Chain()
    {
        Geometry g;
        g.size = {6, 5, 4};
        writeVolumeFile(dir / "ct.nrrd", g, ScalarType::I16, [](int i, int j, int) { return i * 100.0 + j; });
        scene = dir / "scene.yaml";
        writeText(scene, "mgr: 1\nnodes:\n"
                         "  ct: {type: image.volume, file: ct.nrrd}\n"
                         "  hi: {type: image.segment, source: ct, threshold: [300, 1000]}\n"
                         "  lo: {type: image.segment, source: ct, threshold: [0, 99]}\n");
    }
};
}  // namespace

TEST_CASE("runtime/evaluator: re-evaluating an unchanged graph does no work")
{
    Chain chain;
    auto f = loadFile(chain.scene);
    f->evaluator.evaluate(f->scene, f->graph);
    CHECK(f->evaluator.stats().evaluated == 3);
    f->evaluator.resetStats();
    f->evaluator.evaluate(f->scene, f->graph);
    CHECK(f->evaluator.stats().evaluated == 0);
    CHECK(f->evaluator.stats().reused == 3);
    CHECK(f->evaluator.stats().seconds.empty());  // nothing ran, nothing timed
}

TEST_CASE("runtime/evaluator: each evaluated node's time is kept, for mgr info")
{
    Chain chain;
    auto f = loadFile(chain.scene);
    f->evaluator.evaluate(f->scene, f->graph, {"hi"});
    const auto& seconds = f->evaluator.stats().seconds;
    CHECK(seconds.size() == 2);  // ct and hi; lo is not needed
    CHECK(seconds.count("ct") == 1);
    REQUIRE(seconds.count("hi") == 1);
    CHECK(seconds.at("hi") >= 0.0);
    CHECK(seconds.at("hi") < 60.0);
}

TEST_CASE("runtime/evaluator: a changed parameter re-evaluates that node only")
{
    Chain chain;
    SchemaRegistry schemas;
    Evaluator evaluator(schemas);
    Scene scene = loadScene(chain.scene, {}, schemas);
    evaluator.evaluate(scene, Graph::build(scene));
    const auto before = evaluator.hashOf("lo");
    evaluator.resetStats();

    Scene edited = loadScene(chain.scene, LoadOptions{.overrides = {"hi.threshold=[400, 1000]"}, .edits = {}, .addedNodes = {}}, schemas);
    evaluator.evaluate(edited, Graph::build(edited));
    CHECK(evaluator.stats().evaluated == 1);  // hi; ct and lo are reused
    CHECK(evaluator.hashOf("lo") == before);
    const auto& hi = dynamic_cast<const Labels&>(*evaluator.value("hi"));
    // x = 4, 5 are at or above 400 HU: 2 of 6 columns.
    CHECK(hi.histogram().back().second == 2u * 5u * 4u);
}

TEST_CASE("runtime/evaluator: a rewritten input file invalidates its node and what follows")
{
    Chain chain;
    auto f = loadFile(chain.scene);
    f->evaluator.evaluate(f->scene, f->graph);
    const auto oldHash = f->evaluator.hashOf("hi");
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // a distinct modification time
    Geometry g;
    g.size = {6, 5, 4};
    writeVolumeFile(chain.dir / "ct.nrrd", g, ScalarType::I16, [](int, int, int) { return 500.0; });
    f->evaluator.resetStats();
    f->evaluator.evaluate(f->scene, f->graph);
    CHECK(f->evaluator.stats().evaluated == 3);
    CHECK(f->evaluator.hashOf("hi") != oldHash);
}

TEST_CASE("runtime/evaluator: the disk cache serves a second evaluator")
{
    Chain chain;
    TempDir cache;
    SchemaRegistry schemas;
    const Scene scene = loadScene(chain.scene, {}, schemas);
    const Graph graph = Graph::build(scene);

    Evaluator first(schemas, cache.path());
    first.evaluate(scene, graph);
    CHECK(first.stats().evaluated == 3);

    Evaluator second(schemas, cache.path());
    second.evaluate(scene, graph);
    CHECK(second.stats().loaded == 2);     // the segmentations are cached on disk
    CHECK(second.stats().evaluated == 1);  // image.volume is memory-only: reading it is as fast
    const auto& a = dynamic_cast<const Labels&>(*first.value("hi"));
    const auto& b = dynamic_cast<const Labels&>(*second.value("hi"));
    CHECK(a.data == b.data);
    CHECK(a.geometry.sameGrid(b.geometry));
    REQUIRE(b.table.entries.size() == 1);
    CHECK(b.table.entries[0].name == "hi");
}

TEST_CASE("runtime/evaluator: a damaged cache file is recomputed, not trusted")
{
    Chain chain;
    TempDir cache;
    SchemaRegistry schemas;
    const Scene scene = loadScene(chain.scene, {}, schemas);
    const Graph graph = Graph::build(scene);
    Evaluator first(schemas, cache.path());
    first.evaluate(scene, graph);
    for (const auto& entry : std::filesystem::directory_iterator(cache.path()))
        std::filesystem::resize_file(entry.path(), 40);
    Evaluator second(schemas, cache.path());
    second.evaluate(scene, graph);
    CHECK(second.stats().loaded == 0);
    CHECK(second.stats().evaluated == 3);
}

TEST_CASE("runtime/evaluator: only what the targets need is evaluated")
{
    Chain chain;
    auto f = loadFile(chain.scene);
    f->evaluator.evaluate(f->scene, f->graph, {"lo"});
    CHECK(f->evaluator.stats().evaluated == 2);
}

TEST_CASE("runtime/evaluator: a detached data file or a sidecar that changes re-evaluates its node")
{
    TempDir dir;
    writeText(dir / "v.nhdr", "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2 2\nencoding: raw\ndata file: v.raw\n");
    writeText(dir / "v.raw", std::string(8, '\1'));
    writeText(dir / "s.yaml", "mgr: 1\nnodes:\n  v: {type: image.volume, file: v.nhdr}\n");
    auto f = loadFile(dir / "s.yaml");
    f->evaluator.evaluate(f->scene, f->graph);
    const auto before = f->evaluator.hashOf("v");
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    writeText(dir / "v.raw", std::string(8, '\2'));
    f->evaluator.evaluate(f->scene, f->graph);
    CHECK(f->evaluator.hashOf("v") != before);
    CHECK(f->evaluateAs<Volume>("v")->at(0) == 2);
}

TEST_CASE("runtime/hash: a small file's stamp sees an edit that keeps its size and modification time")
{
    TempDir dir;
    writeText(dir / "a.glsl", "float x = 1.0;");
    const auto time = std::filesystem::last_write_time(dir / "a.glsl");
    const std::uint64_t before = fileStamp(dir / "a.glsl");
    writeText(dir / "a.glsl", "float x = 2.0;");
    std::filesystem::last_write_time(dir / "a.glsl", time);
    CHECK(fileStamp(dir / "a.glsl") != before);
}

TEST_CASE("runtime/evaluator: a node that left the scene is forgotten with its result")
{
    Chain chain;
    SchemaRegistry schemas;
    Evaluator evaluator(schemas);
    Scene scene = loadScene(chain.scene, {}, schemas);
    evaluator.evaluate(scene, Graph::build(scene));
    CHECK(evaluator.memoSize() == 3);
    std::weak_ptr<const PortValue> lo = evaluator.value("lo");
    REQUIRE(!lo.expired());
    // The same file without `lo`.
    writeText(chain.scene, "mgr: 1\nnodes:\n"
                           "  ct: {type: image.volume, file: ct.nrrd}\n"
                           "  hi: {type: image.segment, source: ct, threshold: [300, 1000]}\n");
    Scene fewer = loadScene(chain.scene, {}, schemas);
    evaluator.evaluate(fewer, Graph::build(fewer));
    CHECK(lo.expired());
    CHECK(evaluator.memoSize() == 2);
    CHECK_THROWS_AS(evaluator.value("lo"), RuntimeError);
}
