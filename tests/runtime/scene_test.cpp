#include <doctest/doctest.h>

#include "runtime/engine/node_context.h"
#include "tests/support/harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {
const char* kScene = R"(mgr: 1
nodes:
  ct:
    type: image.volume
    file: ct.nrrd
    window: {center: 40, width: 400}
  bone:
    type: image.segment
    source: ct
    threshold: [200, 3000]
)";

std::unique_ptr<SceneFixture> sceneWithVolume(const std::vector<std::string>& overrides = {})
{
    static TempDir dir;
    Geometry g;
    g.size = {4, 4, 4};
    writeVolumeFile(dir / "ct.nrrd", g, ScalarType::I16, [](int i, int, int) { return i * 100.0; });
    writeText(dir / "scene.yaml", kScene);
    return loadFile(dir / "scene.yaml", overrides);
}
}  // namespace

TEST_CASE("runtime/scene: nodes keep file order, types and marks")
{
    auto f = sceneWithVolume();
    REQUIRE(f->scene.nodes.size() == 2);
    CHECK(f->scene.nodes[0].id == "ct");
    CHECK(f->scene.nodes[1].type == "image.segment");
    CHECK(f->scene.nodes[1].mark.line == 7);
    CHECK(f->scene.markOf(f->scene.nodes[0], "window.width").line == 6);
}

TEST_CASE("runtime/scene: parameters fall back to the schema's defaults")
{
    auto f = sceneWithVolume();
    NodeContext c(f->scene, *f->scene.find("bone"), f->schemas);
    CHECK_FALSE(c.has("open"));
    CHECK(c.number("open") == doctest::Approx(0.0));
    CHECK(c.param("component") == "all");
    CHECK(c.integer("label") == 1);
}

TEST_CASE("runtime/scene: relative files resolve against the scene's folder")
{
    auto f = sceneWithVolume();
    NodeContext c(f->scene, *f->scene.find("ct"), f->schemas);
    CHECK(c.file("file") == f->dir / "ct.nrrd");
}

TEST_CASE("runtime/scene: --set overrides a parameter, typed like the file")
{
    auto f = sceneWithVolume({"ct.window.center=55.5", "bone.threshold=[100, 2000]"});
    NodeContext ct(f->scene, *f->scene.find("ct"), f->schemas);
    CHECK(ct.number("window.center") == doctest::Approx(55.5));
    CHECK(ct.number("window.width") == doctest::Approx(400.0));  // the rest of the mapping stays
    NodeContext bone(f->scene, *f->scene.find("bone"), f->schemas);
    CHECK(bone.param("threshold")[1] == 2000);
}

TEST_CASE("runtime/scene: --set can add a parameter the file does not have")
{
    auto f = sceneWithVolume({"bone.open=1.5"});
    NodeContext bone(f->scene, *f->scene.find("bone"), f->schemas);
    CHECK(bone.number("open") == doctest::Approx(1.5));
}

TEST_CASE("runtime/scene: a mistyped --set is validated and blamed on the command line")
{
    try {
        sceneWithVolume({"ct.window.center=forty"});
        FAIL("no error");
    } catch (const SceneError& e) {
        CHECK(e.nodeId() == "ct");
        CHECK(e.field() == "window.center");
        CHECK(e.path().find("--set ct.window.center=forty") != std::string::npos);
        CHECK(e.message().find("expected a number") != std::string::npos);
    }
}

TEST_CASE("runtime/scene: --set naming a missing node suggests the closest")
{
    try {
        sceneWithVolume({"cct.window.center=1"});
        FAIL("no error");
    } catch (const SceneError& e) {
        CHECK(e.message() == "no such node (did you mean 'ct'?)");
    }
}

TEST_CASE("runtime/scene: an unknown type names the closest registered one")
{
    const SceneError e = expectSceneError("mgr: 1\nnodes:\n  a: {type: image.segmnt, source: a, threshold: [0, 1]}\n");
    CHECK(e.line() == 3);
    CHECK(e.nodeId() == "a");
    CHECK(e.message().find("did you mean 'image.segment'") != std::string::npos);
}

TEST_CASE("runtime/scene: errors print as path:line:col: error: node 'id': field: message")
{
    const SceneError e = expectSceneError("mgr: 1\nnodes:\n  ct: {type: image.volume, file: x.nrrd, window: {center: 1, width: 0}}\n");
    CHECK(e.format().find(":3:") != std::string::npos);
    CHECK(e.format().find(": error: node 'ct': window.width: 0 must be greater than 0") != std::string::npos);
}
