// A value type registered here alone, in a test file: it flows through the graph, the disk
// cache, `mgr info`, `mgr probe`, `mgr export`, a fragment's data input and the GPU, with no
// change anywhere else.
#include <doctest/doctest.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <sstream>

#include "runtime/base/paths.h"
#include "runtime/engine/node_context.h"
#include "runtime/engine/value_type.h"
#include "runtime/gl/objects.h"
#include "runtime/glsl/program_builder.h"
#include "tests/support/gl_harness.h"
#include "tools/cli/commands.h"

using namespace mgr;
using namespace mgr::test;
namespace fs = std::filesystem;

namespace {

// A reading in [0, 1].
class Gauge : public PortValue {
public:
    static constexpr PortType kType{"test_gauge"};
    float level = 0.0f;
    PortType type() const override { return kType; }
    std::string describe() const override { return "gauge reading " + std::to_string(level); }
    std::string probe(double, double, double) const override { return "value:  gauge " + std::to_string(level) + "\n"; }
};

// On the GPU: a 1 x 1 texture holding the reading, and the TestGauge struct.
struct GpuGauge : GpuData {
    gl::Texture texture{gl::TextureDesc{GL_TEXTURE_2D, GL_R32F, {1, 1, 1}, GL_NEAREST, GL_CLAMP_TO_EDGE}};
    float level = 0.0f;
    void bind(const gl::Program& p, const std::string& sampler, const std::string& info, unsigned unit) const override
    {
        texture.bind(unit);
        p.set(sampler, static_cast<int>(unit));
        p.set(info + ".level", level);
    }
};

const ValueTypeRegistration gaugeType{ValueTypeDef{
    .type = Gauge::kType,
    .doc = "a test's reading",
    .madeOn = MadeOn::AnyThread,
    .codec = ValueCodec{[](std::ostream& out, const PortValue& v) { codec::put(out, static_cast<const Gauge&>(v).level); },
                        [](std::istream& in) -> PortValuePtr {
                            auto g = std::make_shared<Gauge>();
                            g->level = codec::get<float>(in);
                            return g;
                        }},
    .exporter = ValueExport{{".gauge"},
                            [](const PortValue& v, const fs::path& file) {
                                std::ofstream(file) << static_cast<const Gauge&>(v).level << "\n";
                            }},
    .gpu = GpuBinding{"sampler2D", "TestGauge", fs::path(MGR_TEST_DIR) / "runtime" / "values" / "gauge.glsl",
                      [](const PortValue& v) -> std::shared_ptr<const GpuData> {
                          auto g = std::make_shared<GpuGauge>();
                          g->level = static_cast<const Gauge&>(v).level;
                          g->texture.upload({GL_RED, GL_FLOAT, &g->level});
                          return g;
                      }},
}};

int evaluations = 0;

const NodeRegistration gaugeNode{NodeTypeDef{
    .name = "test.gauge",
    .doc = "A reading, for the value type test.",
    .inputs = {},
    .outputs = {{"reading", Gauge::kType, "the reading"}},
    .fileParams = {},
    .cache = CachePolicy::Disk,
    .check = {},
    .evaluate = [](NodeContext& c) -> Outputs {
        ++evaluations;
        auto g = std::make_shared<Gauge>();
        g->level = static_cast<float>(c.number("level"));
        return {{"reading", g}};
    },
    .schema = [](const NodeSpec&, const Scene&) {
        return Json::parse(R"({"type": "object", "required": ["type", "level"], "additionalProperties": false,
                               "properties": {"type": {"const": "test.gauge"}, "level": {"type": "number", "minimum": 0, "maximum": 1}}})");
    },
}};

// The gauge read by a fragment through both its sampler and its info struct: red from the
// texture, green from the struct, inside a phantom's box.
std::string sceneText(double level)
{
    return "mgr: 1\nnodes:\n"
           "  box: {type: image.phantom, kind: ellipsoid, size: [16, 16, 16], spacing: [1, 1, 1]}\n"
           "  gauge: {type: test.gauge, level: " + std::to_string(level) + "}\n"
           "  show:\n    type: shader.fragment\n    inputs: {g: gauge}\n    source: |\n"
           "      /*--- mgr-fragment\n      name: show_gauge\n      stage: classify\n"
           "      inputs: {g: {type: test_gauge}}\n      outputs: {color: {type: vec4}}\n      ---*/\n"
           "      void mgr_show_gauge(sampler2D g, TestGauge g_info, out vec4 color)\n      {\n"
           "          color = vec4(texture(g, vec2(0.5)).r, g_info.level, 0.0, 1.0);\n      }\n"
           "  view: {type: compositor.raycast, volume: box.intensity, color: show.color}\n"
           "output: {size: [8, 8]}\n";
}

// What a command printed on stdout.
std::string printed(const std::function<int()>& command)
{
    std::ostringstream out;
    auto* old = std::cout.rdbuf(out.rdbuf());
    const int code = cli::guarded(command);
    std::cout.rdbuf(old);
    CHECK(code == 0);
    return out.str();
}

}  // namespace

TEST_CASE("runtime/value_type: a type registered in a test is found by name and wired by the graph")
{
    CHECK(portTypeFromName("test_gauge") == Gauge::kType);
    CHECK(valueType(Gauge::kType).gpu->infoStruct == "TestGauge");
    const auto decl = valueTypeDeclarations();
    CHECK(std::count(decl.begin(), decl.end(), fs::path(MGR_TEST_DIR) / "runtime" / "values" / "gauge.glsl") == 1);
    // A gauge is no volume: wiring it to a volume input is a port-type error naming both ends.
    const SceneError e = expectSceneError("mgr: 1\nnodes:\n  gauge: {type: test.gauge, level: 0.5}\n"
                                          "  seg: {type: image.segment, source: gauge, threshold: [0, 1]}\n");
    CHECK(e.nodeId() == "seg");
    CHECK(std::string(e.what()).find("test_gauge") != std::string::npos);
}

TEST_CASE("runtime/value_type: a test's type reaches a fragment and the GPU" * doctest::test_suite("gl"))
{
    for (const double level : {0.25, 0.75}) {
        auto f = loadYaml(sceneText(level));
        FrameRequest r;
        r.size = {8, 8};
        const Frame frame = renderView(*f, "view", r);
        const size_t centre = 4 * (4 * 8 + 4);
        CHECK(frame.rgba[centre] == doctest::Approx(level).epsilon(0.01));      // from the texture
        CHECK(frame.rgba[centre + 1] == doctest::Approx(level).epsilon(0.01));  // from the info struct
    }
}

TEST_CASE("runtime/value_type: a test's type is kept in the disk cache, described, probed and exported")
{
    TempDir dir;
    writeText(dir / "scene.yaml", sceneText(0.5));
    {
        SchemaRegistry schemas;
        Evaluator first(schemas, dir.path() / "cache");
        Scene scene = loadScene(dir / "scene.yaml", {}, schemas);
        const Graph graph = Graph::build(scene);
        evaluations = 0;
        first.evaluate(scene, graph, {"gauge"});
        CHECK(evaluations == 1);
        Evaluator second(schemas, dir.path() / "cache");
        second.evaluate(scene, graph, {"gauge"});
        CHECK(evaluations == 1);  // read back, not evaluated
        CHECK(second.stats().loaded == 1);
        CHECK(dynamic_cast<const Gauge&>(*second.value("gauge")).level == doctest::Approx(0.5));
    }
    cli::SceneOptions options{(dir / "scene.yaml").string(), {}, (dir / "cache").string(), false};
    const std::string info = printed([&] { return cli::infoCommand(options.scene, options, {}); });
    CHECK(info.find("reading: test_gauge, gauge reading 0.5") != std::string::npos);
    const std::string probe = printed([&] { return cli::probeCommand(options, "gauge", "0,0,0"); });
    CHECK(probe.find("node:   gauge (test_gauge)") != std::string::npos);
    CHECK(probe.find("value:  gauge 0.5") != std::string::npos);
    printed([&] { return cli::exportCommand(options, "gauge", (dir / "g.gauge").string()); });
    CHECK(readFile(dir / "g.gauge").find("0.5") == 0);
    // Only its own extension: anything else is refused before writing.
    std::ostringstream err;
    auto* old = std::cerr.rdbuf(err.rdbuf());
    const int code = cli::guarded([&] { return cli::exportCommand(options, "gauge", (dir / "g.png").string()); });
    std::cerr.rdbuf(old);
    CHECK(code == 2);
    CHECK(err.str().find("a test_gauge is written as .gauge") != std::string::npos);
    CHECK_FALSE(fs::exists(dir / "g.png"));
}
