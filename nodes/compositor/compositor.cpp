#include "nodes/compositor/compositor.h"

#include <map>

#include "nodes/shader/fragment.h"
#include "runtime/gl/context.h"
#include "runtime/render/program_state.h"
#include "runtime/base/text.h"

namespace mgr::compositor {

namespace {

void requireSink(NodeContext& c)
{
    if (!c.has("color") && !c.has("accumulated"))
        throw c.error("", "needs 'color' (a vec4 fragment output) or 'accumulated' (a composite fragment)");
}

std::unique_ptr<Program> makeProgram(NodeContext& c, const std::string& templateName,
                                     const std::map<std::string, std::shared_ptr<const FragmentValue>>& sinks)
{
    auto p = std::make_unique<Program>();
    p->tmpl = TemplateDef::load(templateFile(templateName));
    p->request.compositorTemplate = &p->tmpl;
    p->request.compositorId = c.id();
    p->request.compositorMark = c.node().mark;
    for (const auto& [name, f] : sinks) {
        if (!p->tmpl.sink(name))
            throw c.error(name, "the " + templateName + " compositor has no '" + name + "' sink");
        p->request.sinks[name] = SinkBinding{f, splitReferencePort(c.text(name), f->def->outputs.front().name), name};
    }
    p->generated = generateProgram(p->request);
    return p;
}

// A fragment node's value without evaluating data nodes: enough to generate and compile.
std::shared_ptr<const FragmentValue> dryFragment(const Scene& scene, const std::string& reference,
                                                 std::map<std::string, std::shared_ptr<const FragmentValue>>& built)
{
    const std::string id = splitReference(reference).first;
    if (auto it = built.find(id); it != built.end()) return it->second;
    const NodeSpec& node = *scene.find(id);
    if (node.type != "shader.fragment") return nullptr;
    auto f = buildFragment(scene, node, [&](const std::string& key) -> PortValuePtr {
        return dryFragment(scene, jsonAt(node.params, split(key, '.'))->get<std::string>(), built);
    });
    return built[id] = f;
}

}  // namespace

const std::vector<std::string>& sinkNames()
{
    static const std::vector<std::string> names{"color", "position", "accumulated"};
    return names;
}

std::vector<std::filesystem::path> shaderFiles(const std::vector<std::string>& names)
{
    std::vector<std::filesystem::path> files{shaderDir() / "compositors" / "ray_builtins.yaml"};
    for (const auto& name : names) files.push_back(shaderDir() / "compositors" / name);
    return files;
}

std::string templateFile(const std::string& name) { return (shaderDir() / "compositors" / (name + ".glsl")).string(); }
std::string vertexFile(const std::string& name) { return (shaderDir() / "compositors" / (name + ".vert.glsl")).string(); }

std::unique_ptr<Program> liveProgram(NodeContext& c, const std::string& templateName)
{
    requireSink(c);
    std::map<std::string, std::shared_ptr<const FragmentValue>> sinks;
    for (const auto& name : sinkNames())
        if (c.has(name)) sinks[name] = std::dynamic_pointer_cast<const FragmentValue>(c.input(name));
    return makeProgram(c, templateName, sinks);
}

std::unique_ptr<Program> dryProgram(NodeContext& c, const std::string& templateName)
{
    requireSink(c);
    std::map<std::string, std::shared_ptr<const FragmentValue>> built, sinks;
    for (const auto& name : sinkNames())
        if (c.has(name)) sinks[name] = dryFragment(c.scene(), c.text(name), built);
    return makeProgram(c, templateName, sinks);
}

void compileDry(NodeContext& c, const std::string& templateName, const std::string& vertexName)
{
    const auto p = dryProgram(c, templateName);
    gl::sharedContext();
    compileProgram(p->generated, p->request, vertexFile(vertexName));
}

}  // namespace mgr::compositor
