#include <doctest/doctest.h>

#include <chrono>
#include <thread>

#include "runtime/live/watcher.h"
#include "tests/support/harness.h"

using namespace mgr;
using namespace mgr::test;
namespace fs = std::filesystem;

namespace {
// inotify events are queued by the kernel at once; a short grace covers slow machines.
std::vector<fs::path> changesAfter(FileWatcher& w)
{
    for (int i = 0; i < 50; ++i) {
        auto c = w.changes();
        if (!c.empty()) return c;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return {};
}
}  // namespace

TEST_CASE("runtime/live/watcher: in-place writes, rename-and-replace, removal, other files ignored")
{
    TempDir dir;
    writeText(dir / "scene.yaml", "a");
    writeText(dir / "other.txt", "a");
    FileWatcher w;
    w.watch({dir / "scene.yaml"});
    CHECK(w.changes().empty());

    writeText(dir / "other.txt", "b");
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    CHECK(w.changes().empty());

    writeText(dir / "scene.yaml", "b");
    auto c = changesAfter(w);
    REQUIRE(c.size() == 1);
    CHECK(c[0] == watchKey(dir / "scene.yaml"));

    // Editors that save by writing a new file and renaming it over the old one.
    writeText(dir / ".scene.yaml.swp", "c");
    fs::rename(dir / ".scene.yaml.swp", dir / "scene.yaml");
    CHECK(changesAfter(w).size() == 1);
    writeText(dir / "scene.yaml", "d");  // the watch survives the rename
    CHECK(changesAfter(w).size() == 1);

    fs::remove(dir / "scene.yaml");
    CHECK(changesAfter(w).size() == 1);
    writeText(dir / "scene.yaml", "e");  // and sees it come back
    CHECK(changesAfter(w).size() == 1);
}

TEST_CASE("runtime/live/watcher: a new watch list replaces the old one")
{
    TempDir dir;
    fs::create_directories(dir / "sub");
    writeText(dir / "a.glsl", "a");
    writeText(dir / "sub" / "b.glsl", "b");
    FileWatcher w;
    w.watch({dir / "a.glsl"});
    w.watch({dir / "sub" / "b.glsl"});
    writeText(dir / "a.glsl", "a2");
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    CHECK(w.changes().empty());
    writeText(dir / "sub" / "b.glsl", "b2");
    CHECK(changesAfter(w) == std::vector<fs::path>{watchKey(dir / "sub" / "b.glsl")});
}
