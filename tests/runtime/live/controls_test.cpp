#include <doctest/doctest.h>

#include "runtime/glsl/program_builder.h"
#include "runtime/live/controls.h"
#include "tests/support/harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {

const Control* find(const std::vector<NodeControls>& nodes, const std::string& id, const std::string& key)
{
    for (const auto& n : nodes)
        if (n.id == id)
            for (const auto& c : n.controls)
                if (c.key == key) return &c;
    return nullptr;
}

std::string scene()
{
    const std::string fragments = (shaderDir() / "fragments").string();
    return "mgr: 1\nnodes:\n"
           "  ct: {type: image.volume, file: ct.nrrd, window: {center: 40, width: 400}}\n"
           "  tf: {type: transfer.function, points: [[-1000, 0, 0, 0, 0], [500, 1, 0.9, 0.8, 0.5]]}\n"
           "  value: {type: shader.fragment, file: " + fragments + "/sample.glsl, inputs: {volume: ct}}\n"
           "  grad: {type: shader.fragment, file: " + fragments + "/gradient.glsl, inputs: {volume: ct}}\n"
           "  classify: {type: shader.fragment, file: " + fragments + "/tf1d.glsl, inputs: {value: value.value, lut: tf}}\n"
           "  shade: {type: shader.fragment, file: " + fragments + "/phong.glsl, inputs: {color: classify.color, gradient: grad.gradient},"
           " params: {ambient: 0.4}}\n"
           "  view: {type: compositor.raycast, volume: ct, color: shade.shaded}\n";
}

}  // namespace

TEST_CASE("runtime/live/controls: widgets come from schemas and fragment headers, values from the scene")
{
    TempDir dir;
    Geometry g;
    g.size = {4, 4, 4};
    writeVolumeFile(dir / "ct.nrrd", g, ScalarType::I16, [](int i, int, int) { return i; });
    writeText(dir / "scene.yaml", scene());
    auto f = loadFile(dir / "scene.yaml");
    const auto nodes = controlsOf(f->scene, f->schemas);

    const Control* ambient = find(nodes, "shade", "params.ambient");
    REQUIRE(ambient);
    CHECK(ambient->kind == ControlKind::Number);
    CHECK(ambient->min == 0.0);
    CHECK(ambient->max == 1.0);
    CHECK(ambient->value == 0.4);                                          // as written
    CHECK(find(nodes, "shade", "params.shininess")->value == 24.0);        // the header's default
    CHECK(find(nodes, "shade", "params.min_gradient")->max == std::nullopt);  // a drag field

    const Control* skipping = find(nodes, "view", "empty_space");
    REQUIRE(skipping);
    CHECK(skipping->kind == ControlKind::Choice);
    CHECK(skipping->options == std::vector<std::string>{"auto", "off"});
    CHECK(find(nodes, "view", "seed")->kind == ControlKind::Integer);

    // The compositor's colour: every vec4 fragment output, and nothing else.
    const Control* color = find(nodes, "view", "color");
    REQUIRE(color);
    CHECK(color->kind == ControlKind::Choice);
    CHECK(color->options == std::vector<std::string>{"classify.color", "shade.shaded"});
    CHECK(find(nodes, "view", "volume")->options == std::vector<std::string>{"ct"});

    CHECK(find(nodes, "tf", "points")->kind == ControlKind::Curve);
    CHECK(find(nodes, "ct", "transform")->kind == ControlKind::Transform);
    CHECK(find(nodes, "ct", "window.center")->kind == ControlKind::Number);
    CHECK(find(nodes, "ct", "window.center")->value == 40);
    CHECK(find(nodes, "ct", "file")->kind == ControlKind::Text);
    CHECK(find(nodes, "classify", "params.opacity")->kind == ControlKind::Number);
    // What the node does not use is not offered: no raw layout for a NRRD file (its fields need
    // raw.size, which the scene does not give), no value-less numbers.
    for (const auto& n : nodes)
        for (const auto& c : n.controls) {
            CAPTURE(n.id + "." + c.key);
            CHECK(c.key.rfind("raw.", 0) != 0);
            CHECK_FALSE(((c.kind == ControlKind::Number || c.kind == ControlKind::Integer) && c.value.is_null()));
        }
}

TEST_CASE("runtime/live/controls: colours from the schema's [0, 1] items and from the header's hint")
{
    const std::string fragments = (shaderDir() / "fragments").string();
    auto f = loadYaml("mgr: 1\nnodes:\n"
                      "  p: {type: image.phantom, kind: ellipsoid, size: [8, 8, 8]}\n"
                      "  skin: {type: image.segment, source: p.intensity, threshold: [0, 2000], color: [1, 0.5, 0.2]}\n"
                      "  v: {type: shader.fragment, file: " + fragments + "/sample.glsl, inputs: {volume: p.intensity}}\n"
                      "  gr: {type: shader.fragment, file: " + fragments + "/gradient.glsl, inputs: {volume: p.intensity}}\n"
                      "  gooch: {type: shader.fragment, file: " + fragments + "/gooch.glsl, inputs: {color: c.color, gradient: gr.gradient}}\n"
                      "  c: {type: shader.fragment, file: " + fragments + "/grayscale.glsl, inputs: {level: v.value}}\n");
    const auto nodes = controlsOf(f->scene, f->schemas);
    const Control* skin = find(nodes, "skin", "color");
    REQUIRE(skin);
    CHECK(skin->kind == ControlKind::Color);
    CHECK(skin->value == Json::array({1, 0.5, 0.2}));
    int colors = 0;
    for (const auto& n : nodes)
        if (n.id == "gooch")
            for (const auto& c : n.controls) colors += c.kind == ControlKind::Color;
    CHECK(colors >= 2);  // its warm and cool tones
}
