#include <doctest/doctest.h>

#include <chrono>
#include <numeric>
#include <thread>

#include "runtime/glsl/program_builder.h"

#include "runtime/live/histogram.h"
#include "runtime/live/live_scene.h"
#include "tests/support/harness.h"

using namespace mgr;
using namespace mgr::test;

TEST_CASE("runtime/live/histogram: the transfer function's volume is found upstream, and its histogram counts every voxel")
{
    TempDir dir;
    Geometry g;
    g.size = {8, 4, 2};
    // Half the voxels at -1000, a quarter at 0, a quarter at 1000.
    writeVolumeFile(dir / "ct.nrrd", g, ScalarType::I16, [](int i, int, int) { return i < 4 ? -1000 : i < 6 ? 0 : 1000; });
    const std::string f = (shaderDir() / "fragments").string();
    writeText(dir / "scene.yaml",
              "mgr: 1\nnodes:\n"
              "  ct: {type: image.volume, file: ct.nrrd}\n"
              "  tf: {type: transfer.function, points: [[-1000, 0, 0, 0, 0], [1000, 1, 1, 1, 1]]}\n"
              "  value: {type: shader.fragment, file: " + f + "/sample.glsl, inputs: {volume: ct}}\n"
              "  classify: {type: shader.fragment, file: " + f + "/tf1d.glsl, inputs: {value: value.value, lut: tf}}\n"
              "  view: {type: compositor.raycast, volume: ct, color: classify.color}\n");
    LiveScene live({dir / "scene.yaml", {}, std::nullopt, ""});
    live.reload();
    for (int i = 0; i < 2000 && !live.poll(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    REQUIRE(live.scene());
    REQUIRE(live.graph());
    CHECK(volumeFeeding(*live.graph(), "tf") == std::optional<std::string>("ct.volume"));
    CHECK_FALSE(volumeFeeding(*live.graph(), "view"));  // nothing reads the compositor
    const ValueHistogram* h = live.histogramFor("tf");
    REQUIRE(h);
    CHECK(h->source == "ct.volume");
    CHECK(h->lo == -1000);
    CHECK(h->hi == 1000);
    CHECK(std::accumulate(h->counts.begin(), h->counts.end(), 0.0) == 64);
    CHECK(h->counts.front() == 32);
    CHECK(h->counts.back() == 16);
    CHECK(h->counts[h->counts.size() / 2] == 16);
    CHECK(live.histogramFor("tf") == h);  // computed once per scene
}
