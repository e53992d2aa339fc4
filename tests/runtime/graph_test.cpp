#include <doctest/doctest.h>

#include "runtime/engine/graph.h"
#include "tests/support/harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {
// Segments need no files: they form graphs whose shape is all these tests care about.
std::string segment(const std::string& id, const std::string& source)
{
    return "  " + id + ": {type: image.segment, source: " + source + ", threshold: [0, 1]}\n";
}

Graph graphOf(const std::string& nodes)
{
    SchemaRegistry schemas;
    const Scene scene = parseScene("mgr: 1\nnodes:\n" + nodes, "g.yaml", ".", {}, schemas);
    return Graph::build(scene);
}

SceneError graphError(const std::string& nodes)
{
    try {
        graphOf(nodes);
    } catch (const SceneError& e) {
        return e;
    }
    FAIL("no error");
    return SceneError({}, "", "", "");
}
}  // namespace

TEST_CASE("runtime/graph: producers come before consumers, ties in file order")
{
    const Graph g = graphOf(segment("d", "c") + segment("c", "a") + "  a: {type: image.volume, file: a.nrrd}\n" +
                            segment("b", "a"));
    CHECK(g.order() == std::vector<std::string>{"a", "c", "d", "b"});
    CHECK(g.edges().size() == 3);
}

TEST_CASE("runtime/graph: closure is a target and everything upstream of it")
{
    const Graph g = graphOf("  a: {type: image.volume, file: a.nrrd}\n" + segment("b", "a") + segment("c", "b") +
                            segment("x", "a"));
    CHECK(g.closure({"c"}) == std::vector<std::string>{"a", "b", "c"});
}

TEST_CASE("runtime/graph: a cycle is reported with its path")
{
    const SceneError e = graphError(segment("a", "c") + segment("b", "a") + segment("c", "b"));
    CHECK(e.message() == "cycle: a -> b -> c -> a");
    CHECK(e.field() == "source");
    CHECK(e.line() == 3);
}

TEST_CASE("runtime/graph: a dangling reference names the closest id")
{
    const SceneError e = graphError("  skull: {type: image.volume, file: a.nrrd}\n" + segment("b", "skul"));
    CHECK(e.nodeId() == "b");
    CHECK(e.message() == "no node named 'skul' (did you mean 'skull'?)");
}

TEST_CASE("runtime/graph: a wrong port type names both ends")
{
    const SceneError e = graphError("  photo: {type: image.2d, file: p.png}\n" + segment("b", "photo"));
    CHECK(e.message() == "expects volume or labels, but 'photo' (image.2d) outputs image2d");
}

TEST_CASE("runtime/graph: named outputs are chosen with id.port")
{
    const Graph g = graphOf("  a: {type: image.volume, file: a.nrrd}\n" + segment("b", "a.volume"));
    REQUIRE(g.edges().size() == 1);
    CHECK(g.edges()[0].port == "volume");
    const SceneError e = graphError("  a: {type: image.volume, file: a.nrrd}\n" + segment("b", "a.dose"));
    CHECK(e.message() == "node 'a' (image.volume) has no output 'dose'; it has: volume");
}

TEST_CASE("runtime/graph: toDot lists every node and edge")
{
    SchemaRegistry schemas;
    const Scene scene = parseScene(
        "mgr: 1\nnodes:\n  a: {type: image.volume, file: a.nrrd}\n" + segment("b", "a"), "g.yaml", ".", {}, schemas);
    const std::string dot = Graph::build(scene).toDot(scene);
    CHECK(dot.find("\"a\" -> \"b\" [label=\"source (volume)\"]") != std::string::npos);
    CHECK(dot.find("image.segment") != std::string::npos);
}

TEST_CASE("runtime/graph: chains and cycles as long as a scene may hold are walked without recursion")
{
    std::string chain = segment("n0", "n9999");
    for (int i = 1; i < 10000; ++i) chain += segment("n" + std::to_string(i), "n" + std::to_string(i - 1));
    const SceneError e = graphError(chain);
    CHECK(e.nodeId() == "n0");
    // The loop's ends and a count, not ten thousand names.
    CHECK(e.message().find("n0 -> n1 -> n2 -> n3 -> n4 -> (9991 more) -> n9996") != std::string::npos);
    CHECK(e.message().size() < 200);
}

TEST_CASE("runtime/graph: a chain of ten thousand nodes orders")
{
    std::string chain = "  n0: {type: image.phantom}\n";
    for (int i = 1; i < 10000; ++i) chain += segment("n" + std::to_string(i), "n" + std::to_string(i - 1));
    const Graph g = graphOf(chain);
    CHECK(g.order().front() == "n0");
    CHECK(g.order().back() == "n9999");
}
