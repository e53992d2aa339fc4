#include "tests/support/gl_harness.h"

#include <cmath>

#include "runtime/gl/pipeline.h"
#include "runtime/glsl/fragment_cache.h"
#include "runtime/render/program_state.h"

namespace mgr::test {

namespace fs = std::filesystem;

namespace {

std::string typeOf(const ProbeValue& v)
{
    if (std::holds_alternative<float>(v)) return "float";
    if (std::holds_alternative<glm::vec3>(v)) return "vec3";
    if (std::holds_alternative<glm::vec4>(v)) return "vec4";
    return "data";
}

Json jsonOf(const ProbeValue& v)
{
    if (const auto* f = std::get_if<float>(&v)) return *f;
    if (const auto* a = std::get_if<glm::vec3>(&v)) return Json::array({a->x, a->y, a->z});
    const auto& b = std::get<glm::vec4>(v);
    return Json::array({b.x, b.y, b.z, b.w});
}

// A value input as the output of a constant fragment (tests/support/fragments/).
std::shared_ptr<const FragmentValue> constant(const ProbeValue& v, const std::string& name)
{
    auto f = std::make_shared<FragmentValue>();
    f->nodeId = "in_" + name;
    f->def = cachedFragment(fs::path(MGR_TEST_DIR) / "support" / "fragments" / ("constant_" + typeOf(v) + ".glsl"));
    f->params["value"] = jsonOf(v);
    f->mark = {"test", 1, 1};
    f->scenePath = "test";
    return f;
}

std::shared_ptr<FragmentValue> probeFragment(const std::string& name, const Json& params, const ProbeCase& probe)
{
    auto f = std::make_shared<FragmentValue>();
    f->nodeId = "probe";
    f->def = cachedFragment(shaderDir() / "fragments" / (name + ".glsl"));
    f->mark = {"test", 1, 1};
    f->scenePath = "test";
    for (const auto& p : f->def->params) f->params[p.name] = params.contains(p.name) ? params[p.name] : p.defaultValue;
    for (const auto& in : f->def->inputs) {
        FragmentBinding b;
        const auto it = probe.inputs.find(in.name);
        if (!in.builtin.empty() && it == probe.inputs.end()) {
            b.builtin = in.builtin;  // a builtin input takes the probe's builtin unless the case gives a value
        } else {
            if (it == probe.inputs.end()) throw RuntimeError("runFragment: no value for input '" + in.name + "'");
            if (in.isData()) {
                b.data = std::get<PortValuePtr>(it->second);
                b.reference = "data_" + in.name;
            } else {
                if (typeOf(it->second) != in.type) throw RuntimeError("runFragment: input '" + in.name + "' is a " + in.type);
                b.fragment = constant(it->second, in.name);
                b.port = "out_value";
            }
        }
        f->inputs[in.name] = b;
    }
    return f;
}

}  // namespace

glm::vec4 runFragment(const std::string& name, const Json& params, const ProbeCase& probe, const std::string& output)
{
    const auto f = probeFragment(name, params, probe);
    return runFragmentValue(f, output.empty() ? f->def->outputs.front().name : output, probe);
}

glm::vec4 runFragmentValue(const std::shared_ptr<const FragmentValue>& f, const std::string& output, const ProbeCase& probe)
{
    const auto gpu = GpuContext::shared();
    const FragmentPort* out = f->def->output(output);
    if (!out) throw RuntimeError("runFragment: no output '" + output + "'");
    const auto tmpl = cachedTemplate(fs::path(MGR_TEST_DIR) / "support" / "fragment_probe.glsl");
    ProgramRequest request;
    request.compositorTemplate = tmpl.get();
    request.compositorId = "probe";
    request.compositorMark = {"test", 1, 1};
    request.sinks["result_" + out->type] = SinkBinding{f, out->name, "result"};
    const GeneratedProgram generated = generateProgram(request);
    const auto program = compileProgram(*gpu, generated, request, (shaderDir() / "compositors" / "fullscreen.vert.glsl").string());
    gl::Framebuffer target(gl::FramebufferDesc{{1, 1}, GL_RGBA32F, false});
    bindFragments(*program, generated, uploadData(*gpu, generated), 1, probe.time);
    program->set("u_unwarped", probe.unwarped.value_or(probe.position));
    program->set("u_position", probe.position);
    program->set("u_direction", probe.direction);
    program->set("u_accumulated", probe.accumulated);
    program->set("u_step", probe.step);
    program->set("u_normal", probe.normal);
    program->set("u_facing", probe.facing);
    program->set("u_uvt", probe.uvt);
    program->set("u_split", probe.split);
    program->set("u_medial", probe.medial);
    program->set("u_time", probe.time);
    gl::draw(gpu->gl(), {.target = &target, .program = program.get()});
    const auto pixel = target.readColor();
    return {pixel[0], pixel[1], pixel[2], pixel[3]};
}

std::vector<float> runFragment(const std::string& name, const std::map<std::string, float>& params,
                               const std::vector<float>& values)
{
    const auto def = cachedFragment(shaderDir() / "fragments" / (name + ".glsl"));
    std::string input;
    for (const auto& in : def->inputs)
        if (in.builtin.empty()) input = in.name;
    Json p = Json::object();
    for (const auto& [k, v] : params) p[k] = v;
    std::vector<float> out;
    for (float v : values) {
        ProbeCase c;
        c.inputs[input] = v;
        out.push_back(runFragment(name, p, c).x);
    }
    return out;
}

Frame renderView(SceneFixture& scene, const std::string& view, const FrameRequest& request)
{
    const auto source = std::dynamic_pointer_cast<const FrameSource>(scene.evaluate(view));
    if (!source) throw RuntimeError("'" + view + "' is not a compositor");
    return source->render(request);
}

ImageStats imageStats(const Frame& frame)
{
    ImageStats s;
    const size_t n = static_cast<size_t>(frame.size.x) * static_cast<size_t>(frame.size.y);
    auto luminance = [&](size_t i) {
        return 0.2126 * frame.rgba[4 * i] + 0.7152 * frame.rgba[4 * i + 1] + 0.0722 * frame.rgba[4 * i + 2];
    };
    double sum = 0, squares = 0;
    size_t covered = 0;
    for (size_t i = 0; i < n; ++i) {
        const double l = luminance(i);
        sum += l;
        squares += l * l;
        bool differs = false;
        for (int c = 0; c < 3; ++c) differs = differs || std::abs(frame.rgba[4 * i + c] - frame.rgba[c]) > 1.0f / 255;
        covered += differs;
    }
    s.mean = sum / n;
    s.spread = std::sqrt(std::max(0.0, squares / n - s.mean * s.mean));
    s.covered = static_cast<double>(covered) / n;
    return s;
}

}  // namespace mgr::test
