#include <doctest/doctest.h>

#include <chrono>
#include <thread>

#include "runtime/glsl/program_builder.h"
#include "runtime/live/live_scene.h"
#include "runtime/live/watcher.h"
#include "runtime/base/paths.h"
#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;
namespace fs = std::filesystem;

namespace {

// An ellipsoid phantom through a local copy of grayscale.glsl, which the tests edit.
std::string sceneText(double opacity = 0.2)
{
    const std::string fragments = (shaderDir() / "fragments").string();
    return "mgr: 1\nnodes:\n"
           "  p: {type: image.phantom, kind: ellipsoid, size: [40, 40, 40], spacing: [1, 1, 1],"
           " ellipsoid: {radii: [12, 8, 8], value: 1000}}\n"
           "  v: {type: shader.fragment, file: " + fragments + "/sample.glsl, inputs: {volume: p.intensity}}\n"
           "  w: {type: shader.fragment, file: " + fragments + "/window.glsl, inputs: {value: v.value}, params: {center: 0, width: 2000}}\n"
           "  g: {type: shader.fragment, file: gray.glsl, inputs: {level: w.windowed}, params: {opacity: " + std::to_string(opacity) + "}}\n"
           "  view: {type: compositor.raycast, volume: p.intensity, color: g.color}\n";
}

// Polls as the viewer's loop does until the reload is done; true if something changed.
bool settle(LiveScene& live)
{
    bool changed = false;
    for (int i = 0; i < 2000 && (live.busy() || !changed); ++i) {
        changed = live.poll() || changed;
        if (!live.busy()) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return changed;
}

Frame frameOf(const LiveScene& live)
{
    FrameRequest r;
    r.size = {48, 48};
    return live.source()->render(r);
}

struct LiveFixture {
    TempDir dir;
    std::string grayGood = readFile(shaderDir() / "fragments" / "grayscale.glsl");
    LiveFixture()
    {
        writeText(dir / "gray.glsl", grayGood);
        writeText(dir / "scene.yaml", sceneText());
    }
};

}  // namespace

TEST_CASE("runtime/live/live_scene: loads, and a GLSL edit re-evaluates only the fragment and the compositor")
{
    LiveFixture f;
    LiveScene live({f.dir / "scene.yaml", {}, std::nullopt, ""});
    live.reload();
    CHECK(settle(live));
    REQUIRE(live.source());
    CHECK(live.error().empty());
    CHECK(live.stats().evaluated == 5);
    const Frame before = frameOf(live);
    CHECK(imageStats(before).covered > 0.05);
    // The files to watch: the scene, the local fragment, the shared fragments and libraries.
    const auto& files = live.files();
    CHECK(std::count(files.begin(), files.end(), watchKey(f.dir / "gray.glsl")) == 1);
    CHECK(std::count(files.begin(), files.end(), watchKey(shaderDir() / "values" / "volume.glsl")) == 1);
    CHECK(std::count(files.begin(), files.end(), watchKey(shaderDir() / "compositors" / "raycast.glsl")) == 1);

    // Half as bright, in the GLSL.
    std::string darker = f.grayGood;
    const size_t at = darker.find("vec4(vec3(level),");
    REQUIRE(at != std::string::npos);
    darker.replace(at, 18, "vec4(vec3(level) * 0.5,");
    writeText(f.dir / "gray.glsl", darker);
    live.reload();
    CHECK(settle(live));
    CHECK(live.error().empty());
    CHECK(live.generation() == 2);
    CHECK(live.stats().evaluated == 2);  // g and view; the phantom and the other fragments are reused
    CHECK(imageStats(frameOf(live)).mean < imageStats(before).mean * 0.6);
}

TEST_CASE("runtime/live/live_scene: a broken edit keeps the last good scene and reports file and line, the fix recovers")
{
    LiveFixture f;
    LiveScene live({f.dir / "scene.yaml", {}, std::nullopt, ""});
    live.reload();
    settle(live);
    REQUIRE(live.source());
    const auto good = live.source();
    const Frame before = frameOf(live);

    SUBCASE("GLSL that does not compile")
    {
        std::string broken = f.grayGood;
        broken.replace(broken.find("opacity);"), 9, "opacity * undefined_name);");
        writeText(f.dir / "gray.glsl", broken);
        live.reload();
        CHECK(settle(live));
        CHECK(live.error().find("gray.glsl:") != std::string::npos);
        CHECK(live.error().find("undefined_name") != std::string::npos);
    }
    SUBCASE("malformed YAML")
    {
        writeText(f.dir / "scene.yaml", sceneText() + "  bad: [1, 2\n");
        live.reload();
        CHECK(settle(live));
        CHECK(live.error().find("scene.yaml:") != std::string::npos);
        CHECK(live.error().find("malformed YAML") != std::string::npos);
    }
    SUBCASE("a parameter out of range")
    {
        writeText(f.dir / "scene.yaml", sceneText(-3));
        live.reload();
        CHECK(settle(live));
        CHECK(live.error().find("scene.yaml:6:") != std::string::npos);
        CHECK(live.error().find("node 'g'") != std::string::npos);
    }
    SUBCASE("a missing file")
    {
        fs::remove(f.dir / "gray.glsl");
        live.reload();
        CHECK(settle(live));
        CHECK(live.error().find("gray.glsl") != std::string::npos);
    }
    CHECK(live.source() == good);
    CHECK(live.generation() == 1);
    CHECK(frameOf(live).rgba == before.rgba);

    writeText(f.dir / "gray.glsl", f.grayGood);
    writeText(f.dir / "scene.yaml", sceneText(0.4));
    live.reload();
    CHECK(settle(live));
    CHECK(live.error().empty());
    CHECK(live.generation() == 2);
    const Frame after = frameOf(live);
    CHECK(after.rgba != before.rgba);
    CHECK(imageStats(after).covered > 0.05);
}

TEST_CASE("runtime/live/live_scene: panel edits apply over the file, are blamed on the viewer, and save")
{
    LiveFixture f;
    LiveScene live({f.dir / "scene.yaml", {}, std::nullopt, ""});
    live.setEdit("g.params.opacity", 0.6);
    live.reload();
    settle(live);
    REQUIRE(live.scene());
    const NodeSpec* g = live.scene()->find("g");
    CHECK(g->params["params"]["opacity"] == 0.6);
    CHECK(live.scene()->markOf(*g, "params.opacity").path == "viewer (--set g.params.opacity=0.6)");

    live.setEdit("g.params.opacity", 50.0);  // above the header's maximum
    live.reload();
    settle(live);
    CHECK(live.error().find("viewer (--set g.params.opacity=50.0)") != std::string::npos);

    live.setEdit("g.params.opacity", 0.7);
    const std::string saved = editedSceneText(readFile(f.dir / "scene.yaml"), "scene.yaml", live.editTexts());
    writeText(f.dir / "saved.yaml", saved);
    auto s = loadFile(f.dir / "saved.yaml");
    CHECK(s->scene.find("g")->params["params"]["opacity"] == 0.7);
    CHECK(s->scene.find("w")->params["params"]["width"] == 2000);
    CHECK(s->scene.nodes.size() == 5);
}

TEST_CASE("runtime/live/live_scene: a catalog builds on the worker, the GL thread's polls stay short")
{
    TempDir dir;
    writeText(dir / "scene.yaml",
              "mgr: 1\nnodes:\n"
              "  arc: {type: image.phantom, kind: tube, size: [96, 32, 64], spacing: [2, 2, 2]}\n"
              "  tube: {type: shape.medial, fit: {labels: arc.labels, kind: tube, grid: [14, 1], spokes: 16}}\n"
              "  catalog: {type: catalog.scene, shapes: [tube], reference: arc.labels}\n"
              "  uvt: {type: shader.fragment, file: " + (shaderDir() / "fragments" / "catalog_uvt.glsl").string() +
                  ", inputs: {x2u: catalog.x2u}}\n"
              "  view: {type: compositor.raycast, volume: arc.labels, color: uvt.color}\n");
    LiveScene live({dir / "scene.yaml", {}, std::nullopt, ""});
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    live.reload();
    double longestPoll = 0;
    int polls = 0;
    while (live.busy()) {
        const auto t = Clock::now();
        live.poll();
        longestPoll = std::max(longestPoll, std::chrono::duration<double, std::milli>(Clock::now() - t).count());
        ++polls;
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    const double total = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    REQUIRE(live.source());
    CHECK(live.stats().evaluated == 5);
    MESSAGE("reload " << total << " ms, " << polls << " polls, the longest " << longestPoll << " ms");
    // The fit and the catalog ran while the GL thread kept polling; only the compositor ran on it.
    CHECK(polls > 5);
    CHECK(longestPoll < 0.5 * total);
}

TEST_CASE("runtime/live/live_scene: a renamed node's old results are let go")
{
    LiveFixture f;
    LiveScene live({f.dir / "scene.yaml", {}, std::nullopt, ""});
    live.reload();
    REQUIRE(settle(live));
    REQUIRE(live.source());
    const std::size_t kept = live.evaluator().memoSize();
    std::weak_ptr<const PortValue> phantom = live.evaluator().value("p.intensity");
    std::weak_ptr<const PortValue> window = live.evaluator().value("w.windowed");
    REQUIRE(!phantom.expired());
    // Rename the phantom (p -> q) and give the window fragment another id: the old results must go.
    std::string text = sceneText();
    for (const auto& [from, to] : {std::pair<std::string, std::string>{"  p: ", "  q: "}, {"p.intensity", "q.intensity"},
                                   {"  w: ", "  w2: "}, {"w.windowed", "w2.windowed"}})
        for (size_t at; (at = text.find(from)) != std::string::npos;) text.replace(at, from.size(), to);
    writeText(f.dir / "scene.yaml", text);
    live.reload();
    REQUIRE(settle(live));
    CHECK(live.error().empty());
    CHECK(window.expired());  // w's result carried its id: gone with it
    // The phantom is cached by content, so q is p's volume again, not a second copy beside it.
    CHECK(live.evaluator().value("q.intensity") == phantom.lock());
    CHECK(live.evaluator().memoSize() == kept);
}
