#include <doctest/doctest.h>

#include "runtime/glsl/program_builder.h"
#include "tests/support/harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {
std::string fragmentFile(const std::string& name) { return (shaderDir() / "fragments" / (name + ".glsl")).string(); }

// Written out of stage order on purpose: shade first, fetch last.
const std::string kScene = "mgr: 1\nnodes:\n  p: {type: image.phantom, kind: ellipsoid, size: [16, 16, 16]}\n"
                           "  shade: {type: shader.fragment, file: " + fragmentFile("phong") +
                           ", inputs: {color: grey.color, gradient: grad.gradient}}\n"
                           "  grey: {type: shader.fragment, file: " + fragmentFile("grayscale") + ", inputs: {level: w2.windowed}}\n"
                           "  w1: {type: shader.fragment, file: " + fragmentFile("window") + ", inputs: {value: a.value}}\n"
                           "  w2: {type: shader.fragment, file: " + fragmentFile("window") +
                           ", inputs: {value: b.value}, params: {center: 100}}\n"
                           "  grad: {type: shader.fragment, file: " + fragmentFile("gradient") + ", inputs: {volume: p.intensity}}\n"
                           "  a: {type: shader.fragment, file: " + fragmentFile("sample") + ", inputs: {volume: p.intensity}}\n"
                           "  b: {type: shader.fragment, file: " + fragmentFile("sample") + ", inputs: {volume: p.intensity}}\n"
                           "  m: {type: shader.fragment, file: " + fragmentFile("mip") + ", inputs: {level: w1.windowed}}\n";

struct Generated {
    std::unique_ptr<SceneFixture> scene;
    TemplateDef tmpl = TemplateDef::load(shaderDir() / "compositors" / "raycast.glsl");
    ProgramRequest request;
    GeneratedProgram program;

    explicit Generated(const std::string& yaml = kScene, const std::string& colorNode = "shade", const std::string& port = "shaded")
    {
        scene = loadYaml(yaml);
        request.compositorTemplate = &tmpl;
        request.compositorId = "view";
        request.compositorMark = {"s.yaml", 1, 1};
        request.sinks["color"] = SinkBinding{scene->evaluateAs<FragmentValue>(colorNode), port, "color"};
        request.sinks["accumulated"] = SinkBinding{scene->evaluateAs<FragmentValue>("m"), "result", "accumulated"};
        program = generateProgram(request);
    }
};

size_t count(const std::string& text, const std::string& what)
{
    size_t n = 0;
    for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}
}  // namespace

TEST_CASE("runtime/glsl: identifiers are namespaced per node, a fragment's function is defined once")
{
    const Generated g;
    const std::string& src = g.program.source;
    CHECK(count(src, "void mgr_window(") == 1);
    CHECK(count(src, "mgr_window(") == 3);  // the definition and two calls
    CHECK(count(src, "void mgr_sample(") == 1);
    CHECK(src.find("uniform float u_w1_center;") != std::string::npos);
    CHECK(src.find("uniform float u_w2_center;") != std::string::npos);
    CHECK(src.find("mgr_window(v_b_value, u_w2_center, u_w2_width, v_w2_windowed);") != std::string::npos);
    CHECK(src.find("mgr_window(v_a_value, u_w1_center, u_w1_width, v_w1_windowed);") != std::string::npos);
}

TEST_CASE("runtime/glsl: samplers are shared by every fragment that reads the same data")
{
    const Generated g;  // a, b and grad all read p.intensity
    CHECK(count(g.program.source, "uniform sampler3D t_p_intensity;") == 1);
    REQUIRE(g.program.samplers.size() == 1);
    CHECK(g.program.samplers[0].reference == "p.intensity");
}

TEST_CASE("runtime/glsl: calls fill the stage slots in stage order, whatever the file order")
{
    const Generated g;
    const std::string& src = g.program.source;
    const size_t fetch = src.find("mgr_sample(t_p_intensity"), classify = src.find("mgr_window(v_b"),
                 grey = src.find("mgr_grayscale(v_w2"), shade = src.find("mgr_phong(v_grey");
    CHECK(fetch < classify);
    CHECK(classify < grey);  // same stage: dependency order
    CHECK(grey < shade);
    CHECK(src.find("ray_color = v_shade_shaded;") > shade);
    CHECK(g.program.fragments == std::vector<std::string>{"a", "b", "grad", "w1", "w2", "grey", "shade", "m"});
    CHECK(src.find("ray_accumulated = v_m_result;") > src.find("mgr_mip("));
}

TEST_CASE("runtime/glsl: generation is deterministic")
{
    CHECK(Generated().program.source == Generated().program.source);
}

TEST_CASE("runtime/glsl: a value from a later stage is refused, naming both fragments")
{
    const std::string yaml = kScene +
        "  late:\n    type: shader.fragment\n    inputs: {value: w2.windowed}\n    source: |\n"
        "      /*--- mgr-fragment\n      name: late\n      stage: fetch\n      inputs: {value: {type: float}}\n"
        "      outputs: {color: {type: vec4}}\n      ---*/\n      void mgr_late(float value, out vec4 color) { color = vec4(value); }\n";
    try {
        Generated g(yaml, "late", "color");
        FAIL("no error");
    } catch (const SceneError& e) {
        CHECK(e.nodeId() == "late");
        CHECK(e.field() == "inputs.value");
        CHECK(e.message().find("comes from 'w2' (classify stage), which runs after this fetch fragment") != std::string::npos);
    }
}

TEST_CASE("runtime/glsl: #line numbers map a driver message back to its file, line and node")
{
    const Generated g;
    // Find the source string of window.glsl and fake a Mesa message on its line 21.
    int k = -1;
    for (size_t i = 0; i < g.program.sources.size(); ++i)
        if (g.program.sources[i].file.find("window.glsl") != std::string::npos) k = static_cast<int>(i);
    REQUIRE(k > 0);
    const SceneError e = mapShaderError("0:" + std::to_string(k * 100000 + 21) + "(7): error: something wrong\n", g.program,
                                        g.request);
    CHECK((e.nodeId() == "w1" || e.nodeId() == "w2"));
    CHECK(e.message() == "window.glsl:21: error: something wrong");
    // And one in a call site: reported at the node's line in the scene.
    for (size_t i = 0; i < g.program.sources.size(); ++i)
        if (g.program.sources[i].glue && g.program.sources[i].nodeId == "grey") k = static_cast<int>(i);
    const SceneError call = mapShaderError("0:" + std::to_string(k * 100000 + 5) + "(1): error: bad call\n", g.program, g.request);
    CHECK(call.nodeId() == "grey");
    CHECK(call.line() == 5);
}

namespace {
// A tint with an `outside`: where its node's regions do not hold, its colour is its base.
const std::string kTint = "  tint:\n    type: shader.fragment\n    inputs: {base: grey.color@POSITION}\n    source: |\n"
                          "      /*--- mgr-fragment\n      name: tint\n      stage: classify\n"
                          "      inputs: {base: {type: vec4}, position: {type: vec3, builtin: position}}\n"
                          "      outputs: {color: {type: vec4}}\n      outside: {color: base}\n      ---*/\n"
                          "      void mgr_tint(vec4 base, vec3 position, out vec4 color) { color = base * 0.5; }\n"
                          "  move:\n    type: shader.fragment\n    source: |\n"
                          "      /*--- mgr-fragment\n      name: move\n      stage: warp\n"
                          "      inputs: {position: {type: vec3, builtin: position}}\n"
                          "      outputs: {moved: {type: vec3}}\n      ---*/\n"
                          "      void mgr_move(vec3 position, out vec3 moved) { moved = position + 1.0; }\n";

GeneratedProgram tinted(bool regions, const std::string& position = "", bool positionSink = false)
{
    std::string tint = kTint;
    tint.replace(tint.find("@POSITION"), 9, position.empty() ? "" : ", position: " + position);
    auto scene = loadYaml(kScene + tint);
    const TemplateDef tmpl = TemplateDef::load(shaderDir() / "compositors" / "raycast.glsl");
    ProgramRequest request;
    request.compositorTemplate = &tmpl;
    request.compositorId = "view";
    request.compositorMark = {"s.yaml", 1, 1};
    request.regions = regions;
    request.sinks["color"] = SinkBinding{scene->evaluateAs<FragmentValue>("tint"), "color", "color"};
    if (positionSink) request.sinks["position"] = SinkBinding{scene->evaluateAs<FragmentValue>("move"), "moved", "position"};
    return generateProgram(request);
}
}  // namespace

TEST_CASE("runtime/glsl: a fragment with an outside runs under the template's region switch, only at the ray's own point")
{
    const GeneratedProgram on = tinted(true);
    CHECK(on.source.find("#define MGR_REGIONS 16") != std::string::npos);
    CHECK(on.source.find("if (ray_in_regions) mgr_tint(v_grey_color, ray_position, v_tint_color);") != std::string::npos);
    CHECK(on.source.find("else { v_tint_color = v_grey_color; }") != std::string::npos);
    REQUIRE(on.bounded.size() == 1);
    CHECK(on.bounded[0]->nodeId == "tint");
    // Asked not to; its position moved by a warp it reads; every sample moved by a warp sink.
    for (const GeneratedProgram& off : {tinted(false), tinted(true, "move.moved"), tinted(true, "", true)}) {
        CHECK(off.bounded.empty());
        CHECK(off.source.find("#define MGR_REGIONS") == std::string::npos);
        CHECK(off.source.find("if (ray_in_regions)") == std::string::npos);
        CHECK(off.source.find("mgr_tint(v_grey_color, ") != std::string::npos);
    }
}
