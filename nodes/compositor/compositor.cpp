#include "nodes/compositor/compositor.h"

#include "runtime/base/paths.h"
#include "runtime/base/text.h"
#include "runtime/engine/scene.h"
#include "runtime/gl/debug.h"
#include "runtime/glsl/fragment_cache.h"

namespace mgr::compositor {

namespace {

void requireSink(NodeContext& c, const TemplateDef& t)
{
    std::vector<std::string> options;
    for (const auto& name : t.needs) {
        if (c.has(name)) return;
        options.push_back("'" + name + "' (a " + t.sink(name)->type + " fragment output)");
    }
    if (!options.empty()) throw c.error("", "needs " + join(options, " or "));
}

}  // namespace

std::shared_ptr<const TemplateDef> compositorTemplate(const std::string& name) { return cachedTemplate(templateFile(name)); }

NodePorts ports(const NodeSpec& node, const std::string& templateName)
{
    NodePorts p{node.def->inputs, node.def->outputs};
    for (const auto& sink : compositorTemplate(templateName)->sinks)
        p.inputs.push_back({sink.name, {FragmentValue::kType}, Arity::Optional, sink.type});
    return p;
}

Json schema(const NodeSpec& node, const std::string& templateName)
{
    Json s = Json::parse(readFile(node.def->schemaFile()));
    const auto tmpl = compositorTemplate(templateName);
    for (const auto& sink : tmpl->sinks)
        s["properties"][sink.name] = {{"$ref", "../../schemas/common.schema.json#/$defs/node_ref"},
                                      {"description", sink.doc.empty() ? "A " + sink.type + " fragment output." : sink.doc}};
    if (tmpl->needs.size() == 1) s["required"].push_back(tmpl->needs.front());
    return s;
}

std::vector<std::filesystem::path> shaderFiles(const std::vector<std::string>& names)
{
    std::vector<std::filesystem::path> files{shaderDir() / "compositors" / "ray_builtins.yaml"};
    for (const auto& name : names) {
        files.push_back(shaderDir() / "compositors" / name);
        const std::filesystem::path file = files.back();
        if (file.extension() != ".glsl" || file.stem().extension() != "") continue;  // surface.vert.glsl, layers.frag.glsl
        for (const auto& lib : compositorTemplate(file.stem().string())->libraries) files.push_back(shaderDir() / "lib" / (lib + ".glsl"));
    }
    return files;
}

std::string templateFile(const std::string& name) { return (shaderDir() / "compositors" / (name + ".glsl")).string(); }
std::string vertexFile(const std::string& name) { return (shaderDir() / "compositors" / (name + ".vert.glsl")).string(); }

std::unique_ptr<Program> makeProgram(NodeContext& c, const std::string& templateName, const std::vector<std::string>& defines)
{
    auto p = std::make_unique<Program>();
    p->tmpl = compositorTemplate(templateName);
    requireSink(c, *p->tmpl);
    p->request.compositorTemplate = p->tmpl.get();
    p->request.compositorId = c.id();
    p->request.compositorMark = c.node().mark;
    p->request.defines = defines;
    // A template with a region switch belongs to a node with a `regions` parameter (auto / off).
    p->request.regions = !p->tmpl->regionSwitch.empty() && c.text("regions") == "auto";
    for (const auto& sink : p->tmpl->sinks) {
        if (!c.has(sink.name)) continue;
        auto f = std::dynamic_pointer_cast<const FragmentValue>(c.input(sink.name));
        if (!f) throw RuntimeError("node '" + c.id() + "': sink '" + sink.name + "' is not a fragment");
        p->request.sinks[sink.name] = SinkBinding{f, splitReferencePort(c.text(sink.name), f->def->outputs.front().name), sink.name};
    }
    p->generated = generateProgram(p->request);
    return p;
}

Drawn draw(NodeContext& c, const std::string& templateName, const std::string& vertexName, const std::vector<std::string>& defines)
{
    Drawn d;
    d.gpu = c.gpu();
    gl::ScopedNode scope(c.id());
    d.nodeId = c.id();
    d.made = makeProgram(c, templateName, defines);
    d.program = compileProgram(*d.gpu, d.made->generated, d.made->request, vertexFile(vertexName));
    d.data = uploadData(*d.gpu, d.made->generated);
    d.box = d.gpu->uploadAs<GpuVolume>(c.input("volume"));
    d.geometry = c.inputAs<Volume>("volume").geometry;
    d.frame = c.inputAs<Volume>("volume").framing();
    gl::checkErrors("node '" + c.id() + "'");
    return d;
}

void compileDry(NodeContext& c, const std::string& templateName, const std::string& vertexName, const std::vector<std::string>& defines,
                const std::vector<std::string>& vertexDefines)
{
    const auto p = makeProgram(c, templateName, defines);
    compileProgram(*c.gpu(), p->generated, p->request, vertexFile(vertexName), vertexDefines);
}

std::string glsl(NodeContext& c, const std::string& templateName, const std::vector<std::string>& defines)
{
    return makeProgram(c, templateName, defines)->generated.source;
}

}  // namespace mgr::compositor
