#include <doctest/doctest.h>

#include "runtime/glsl/program_builder.h"
#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {
std::string fragmentFile(const std::string& name) { return (shaderDir() / "fragments" / (name + ".glsl")).string(); }

std::string head()
{
    return "mgr: 1\nnodes:\n  p: {type: image.phantom, kind: ellipsoid, size: [16, 16, 16]}\n"
           "  v: {type: shader.fragment, file: " + fragmentFile("sample") + ", inputs: {volume: p.intensity}}\n";
}
}  // namespace

TEST_CASE("nodes/shader.fragment: ports come from the header")
{
    auto f = loadYaml(head() + "  w: {type: shader.fragment, file: " + fragmentFile("window") + ", inputs: {value: v.value}}\n");
    auto w = f->evaluateAs<FragmentValue>("w.windowed");
    CHECK(w->def->name == "window");
    CHECK(w->params["center"] == 40.0);  // the header's default
    CHECK(w->inputs.at("value").fragment->nodeId == "v");
}

TEST_CASE("nodes/shader.fragment: unknown outputs, wrong value types and unknown params are errors at their line")
{
    SceneError e = expectSceneError(head() + "  w: {type: shader.fragment, file: " + fragmentFile("window") +
                                    ", inputs: {value: v.valeu}}\n");
    CHECK(e.line() == 5);
    CHECK(e.message().find("has no output 'valeu' (did you mean 'value'?)") != std::string::npos);
    e = expectSceneError(head() + "  s: {type: shader.fragment, file: " + fragmentFile("phong") +
                         ", inputs: {color: v.value, gradient: v.value}}\n");
    CHECK(e.message() == "expects a vec4, but 'v.value' is a float");
    e = expectSceneError(head() + "  w:\n    type: shader.fragment\n    file: " + fragmentFile("window") +
                         "\n    inputs: {value: v.value}\n    params: {widht: 3}\n");
    CHECK(e.line() == 9);
    CHECK(e.message().find("unknown key 'widht' (did you mean 'width'?)") != std::string::npos);
}

TEST_CASE("nodes/shader.fragment: a GLSL mistake in a file is reported at the node's YAML line")
{
    const std::string scene = head() + "  t:\n    type: shader.fragment\n    file: " +
                              (std::filesystem::path(MGR_SOURCE_DIR) / "nodes" / "shader" / "fixtures" / "typo.glsl").string() +
                              "\n    inputs: {value: v.value}\n  view: {type: compositor.raycast, volume: p.intensity, color: t.color}\n";
    const SceneError e = expectSceneError(scene);
    CHECK(e.nodeId() == "t");
    CHECK(e.line() == 5);
    CHECK(e.message().find("typo.glsl:12:") != std::string::npos);
    CHECK(e.message().find("valeu") != std::string::npos);
}

TEST_CASE("nodes/shader.fragment: inline GLSL, and its mistakes at the scene line they are on")
{
    const std::string fragment =
        "  red:\n    type: shader.fragment\n    inputs: {value: v.value}\n    source: |\n"
        "      /*--- mgr-fragment\n      name: red\n      stage: classify\n      inputs: {value: {type: float}}\n"
        "      outputs: {color: {type: vec4}}\n      ---*/\n"
        "      void mgr_red(float value, out vec4 color)\n      {\n"
        "          color = vec4(1.0, 0.0, 0.0, value > 0.0 ? 1.0 : 0.0)BROKEN;\n      }\n"
        "  view: {type: compositor.raycast, volume: p.intensity, color: red.color}\n";
    const SceneError e = expectSceneError(head() + fragment);
    CHECK(e.nodeId() == "red");
    CHECK(e.field() == "source");
    CHECK(e.line() == 17);  // the line with BROKEN in this YAML

    std::string fixed = fragment;
    fixed.replace(fixed.find("BROKEN"), 6, "");
    auto f = loadYaml(head() + fixed);
    FrameRequest r;
    r.size = {32, 32};
    const Frame frame = renderView(*f, "view", r);
    CHECK(frame.rgba[4 * (16 * 32 + 16)] > 0.9f);      // red in the middle
    CHECK(frame.rgba[4 * (16 * 32 + 16) + 1] < 0.1f);  // and only red
}

TEST_CASE("nodes/shader.fragment: malformed headers are errors at their line, never a crash")
{
    // A header line each: what follows `name: red` in an inline fragment (scene line 7 on).
    const std::vector<std::pair<std::string, std::string>> cases{
        {"order: [1]", "malformed header"},                         // a value of the wrong kind
        {"params: {k: {type: float, default: 1, min: [0]}}", "malformed header"},
        {"outputs: &o {color: {type: vec4}, again: *o}", "an alias refers to a mapping or list that contains it"},
        {"inputs: " + std::string(100, '[') + std::string(100, ']'), "nested deeper than 64 levels"},
        {"stage: [classify", "malformed header"},
        {"same_grid: [color]", "'same_grid' names 'color', which is no data input"},
        {"same_grid: here", "'same_grid' is a list of data inputs"},
        {"reach: {field: f, amount: a}", "'reach' belongs to a warp fragment and names its field input and a float param"},
        {"reach: 3", "'reach' is {field: INPUT, amount: PARAM}"},
        {"outside: [color]", "'outside' is {OUTPUT: INPUT, ...}"},
        {"outside: {color: base}", "'outside' maps 'color' to an input of its type"},  // no such input
        {"inputs: {base: {type: vec3}}\n      outside: {color: base}", "'outside' maps 'color' to an input of its type"},
        {"inputs: {base: {type: vec4}}\n      outside: {colour: base}", "'outside' maps 'colour' to an input of its type"},
        {"inputs: {base: {type: vec4}}\n      outside: {color: base}", "'outside' needs an input with 'builtin: position'"},
        {"region: {map: color, values: k}", "'region' is {map: DATA_INPUT, component: 0-3, values: PARAM}"},  // no outside, no such input
        {"region: {cap: color}", "'region: {cap: INPUT, unless: PARAM}' names the input with 'builtin: cut_normal'"},
    };
    for (const auto& c : cases) {
        const std::string& line = c.first;
        const std::string& message = c.second;
        CAPTURE(line);
        const std::string scene = head() + "  red:\n    type: shader.fragment\n    source: |\n"
                                  "      /*--- mgr-fragment\n      name: red\n      " + line + "\n"
                                  "      stage: classify\n      outputs: {color: {type: vec4}}\n      ---*/\n"
                                  "      void mgr_red(out vec4 color) { color = vec4(1.0); }\n";
        const SceneError e = expectSceneError(scene);
        CHECK(e.nodeId() == "red");
        CHECK(e.message().find(message) != std::string::npos);
    }
    // The header is not a mapping at all.
    const SceneError e = expectSceneError(head() + "  red:\n    type: shader.fragment\n    source: |\n"
                                          "      /*--- mgr-fragment\n      just text\n      ---*/\n");
    CHECK(e.message().find("the header is a mapping") != std::string::npos);
}
