#include <doctest/doctest.h>

#include "tests/support/harness.h"
#include "tools/viewer/panels.h"
#include "tools/viewer/script.h"

using namespace mgr;
using namespace mgr::test;
using namespace mgr::viewer;

TEST_CASE("tools/viewer/script: actions in order, with waits and arguments")
{
    TempDir dir;
    writeText(dir / "s.yaml",
              "- idle: true\n"
              "- {after: 0.5, set: {shade.params.ambient: 0.8}}\n"
              "- replace: {file: tf.yaml, from: tf_red.yaml}\n"
              "- drag: {frames: 30, azimuth: 90}\n"
              "- screenshot: out.png\n"
              "- quit: true\n");
    const auto actions = loadScript(dir / "s.yaml");
    REQUIRE(actions.size() == 6);
    CHECK(actions[0].kind == "idle");
    CHECK(actions[1].kind == "set");
    CHECK(actions[1].after == 0.5);
    CHECK(actions[1].args["shade.params.ambient"] == 0.8);
    CHECK(actions[2].args["from"] == "tf_red.yaml");
    CHECK(actions[3].args["frames"] == 30);
    CHECK(actions[4].line == 5);
}

TEST_CASE("tools/viewer/script: malformed scripts name the line")
{
    TempDir dir;
    auto errorOf = [&](const std::string& text) {
        writeText(dir / "bad.yaml", text);
        try {
            loadScript(dir / "bad.yaml");
        } catch (const SceneError& e) {
            return e.format();
        }
        return std::string("no error");
    };
    CHECK(errorOf("- idle: true\n- screenshoot: a.png\n").find("bad.yaml:2:") != std::string::npos);
    CHECK(errorOf("- idle: true\n- screenshoot: a.png\n").find("unknown action 'screenshoot'") != std::string::npos);
    CHECK(errorOf("- write: {file: a.glsl}\n").find("expected {file: NAME, text: TEXT}") != std::string::npos);
    CHECK(errorOf("- frames: -1\n").find("frames: expected a count") != std::string::npos);
    CHECK(errorOf("- {idle: true, quit: true}\n").find("one action per list item") != std::string::npos);
    CHECK(errorOf("screenshot: a.png\n").find("a script is a list") != std::string::npos);
    CHECK(errorOf("- [unclosed\n").find("malformed YAML") != std::string::npos);
    // Found by fuzzing: arguments of the wrong kind were read as numbers when the action ran.
    CHECK(errorOf("- drag: {frames: \"3mzui 0\", ath: 90}\n").find("bad.yaml:1:") != std::string::npos);
    CHECK(errorOf("- drag: {frames: 5, azimuth: left}\n").find("drag: expected") != std::string::npos);
    CHECK(errorOf("- camera: {azimuth: [1]}\n").find("camera: azimuth, elevation and distance are numbers") != std::string::npos);
    CHECK(errorOf("- expect: {error: maybe}\n").find("expect: {error") != std::string::npos);
    CHECK(errorOf("- frames: 10000000000\n").find("frames: expected a count") != std::string::npos);
}

TEST_CASE("tools/viewer/panels: long paths keep their end (the file name), with an ellipsis at the start")
{
    const auto chars = [](const std::string& s) { return static_cast<float>(s.size()); };
    CHECK(viewer::elideStart("ct.nrrd", 20, chars) == "ct.nrrd");
    const std::string path = "/home/someone/studies/2026/patient-17/ct.nrrd";
    const std::string shown = viewer::elideStart(path, 20, chars);
    CHECK(shown == "...atient-17/ct.nrrd");  // as much of the end as fits in 20
    CHECK(shown.size() == 20);
    CHECK(viewer::elideStart(path, 10, chars).ends_with("ct.nrrd"));
    CHECK(viewer::elideStart("/x/\xc3\xa9t\xc3\xa9.nrrd", 9, chars).rfind("...", 0) == 0);
}

TEST_CASE("tools/viewer/panels: transfer-function presets fit the curve's rows, axis ticks are round values")
{
    const Json bone = viewer::transferPreset("CT bone", 5, -1024, 3071);
    REQUIRE(bone.size() >= 4);
    for (std::size_t k = 0; k < bone.size(); ++k) {
        CHECK(bone[k].size() == 5);
        if (k > 0) CHECK(bone[k][0].get<double>() > bone[k - 1][0].get<double>());  // ordered by value
        CHECK(bone[k][4].get<double>() >= 0);
        CHECK(bone[k][4].get<double>() <= 1);
    }
    CHECK(bone[0][0] == -1000);  // in HU, whatever the data's range
    const Json soft = viewer::transferPreset("CT soft tissue", 2, 0, 1);
    CHECK(soft[0].size() == 2);  // [value, opacity]
    const Json mr = viewer::transferPreset("MR", 5, 100, 900);
    CHECK(mr.front()[0] == 100);  // spread over the data's range
    CHECK(mr.back()[0] == 900);
    CHECK(viewer::transferPreset("nonsense", 5, 0, 1).empty());
    CHECK(viewer::transferPresets().size() == 3);

    CHECK(viewer::axisTicks(-1000, 3000) == std::vector<double>{-1000, 0, 1000, 2000, 3000});
    CHECK(viewer::axisTicks(0, 1) == std::vector<double>{0, 0.2, 0.4, 0.6000000000000001, 0.8, 1});
    CHECK(viewer::axisTicks(5, 5).empty());
}
