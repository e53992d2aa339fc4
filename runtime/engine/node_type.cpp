#include "runtime/engine/node_type.h"

#include <algorithm>

#include "runtime/base/paths.h"
#include "runtime/engine/scene.h"
#include "runtime/engine/scene_error.h"

namespace mgr {

std::filesystem::path NodeTypeDef::schemaFile() const
{
    const size_t dot = name.find('.');
    return nodesDir() / name.substr(0, dot) / (name.substr(dot + 1) + ".schema.json");
}

namespace {
// `port`, or the first output for a bare reference.
const OutputDecl* findOutput(const std::vector<OutputDecl>& outputs, const std::string& port)
{
    if (outputs.empty()) return nullptr;
    if (port.empty()) return &outputs.front();
    for (const auto& o : outputs)
        if (o.name == port) return &o;
    return nullptr;
}
}  // namespace

const OutputDecl* NodeTypeDef::output(const std::string& port) const { return findOutput(outputs, port); }

const OutputDecl* NodePorts::output(const std::string& port) const { return findOutput(outputs, port); }

NodePorts portsOf(const NodeSpec& node, const Scene& scene)
{
    if (node.def->ports) return node.def->ports(node, scene);
    return NodePorts{node.def->inputs, node.def->outputs};
}

NodeRegistry& NodeRegistry::instance()
{
    static NodeRegistry registry;
    return registry;
}

void NodeRegistry::add(NodeTypeDef def)
{
    if (find(def.name)) throw RuntimeError("node type registered twice: " + def.name);
    types_.push_back(std::move(def));
}

const NodeTypeDef* NodeRegistry::find(const std::string& name) const
{
    for (const auto& t : types_)
        if (t.name == name) return &t;
    return nullptr;
}

std::vector<std::string> NodeRegistry::names() const
{
    std::vector<std::string> out;
    for (const auto& t : types_) out.push_back(t.name);
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace mgr
