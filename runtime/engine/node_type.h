#pragma once
// What a node type is: its ports, the files it reads and the function that evaluates it. Each
// node family registers its types from its own folder under nodes/; the runtime has no list.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "runtime/engine/port.h"
#include "runtime/engine/yaml_json.h"

namespace mgr {

class NodeContext;

enum class Arity { One, Optional, Many };

// A parameter that references other nodes: "source: ct", "shapes: [a, b]", "fit.labels: bone".
struct InputDecl {
    std::string key;                // dotted path of the parameter inside the node
    std::vector<PortType> accepts;  // port types it may be wired to
    Arity arity = Arity::One;
    std::string valueType = {};     // for fragment ports: the GLSL type both ends must agree on
};

struct OutputDecl {
    std::string name;
    PortType type;
    std::string doc;
    std::string valueType = {};  // for fragment ports: the GLSL type of the value
};

// A node's ports. Most types have fixed ones; a shader fragment's come from its .glsl header.
struct NodePorts {
    std::vector<InputDecl> inputs;
    std::vector<OutputDecl> outputs;  // the first is what a bare reference "id" means
    const OutputDecl* output(const std::string& port) const;
};

struct NodeSpec;
class Scene;

// How far an evaluated result is kept: for this run only, or also on disk by content hash.
enum class CachePolicy { Memory, Disk };

// Whether a type's evaluate() also runs in the evaluator's dry pass, which runs a graph without
// its data (`mgr validate`, `mgr glsl`): then every input from a type that does not is null.
// Fragments do: a compositor's check compiles the program they make, reading no volume.
enum class DryRun { Skip, Evaluate };

using EvaluateFn = std::function<Outputs(NodeContext&)>;
// Cheap checks that need no evaluation (file headers, sizes) for `mgr validate`.
using CheckFn = std::function<void(NodeContext&)>;

struct NodeTypeDef {
    std::string name;  // "<family>.<kind>"
    std::string doc;
    std::vector<InputDecl> inputs;
    std::vector<OutputDecl> outputs;      // the first is what a bare reference "id" means
    std::vector<std::string> fileParams;  // dotted paths of parameters that name files or folders
    CachePolicy cache = CachePolicy::Memory;
    DryRun dryRun = DryRun::Skip;
    CheckFn check;
    EvaluateFn evaluate;
    // For types whose ports or schema depend on the node (a fragment's header): computed from
    // the node and its scene. Unset: the fixed `inputs`/`outputs` and the schema file.
    std::function<NodePorts(const NodeSpec&, const Scene&)> ports = {};
    std::function<Json(const NodeSpec&, const Scene&)> schema = {};
    // Files the node reads that no parameter names (shader libraries, compositor templates):
    // part of its hash, and watched by the viewer.
    std::function<std::vector<std::filesystem::path>(const NodeSpec&, const Scene&)> implicitFiles = {};
    // Compositors: the GLSL they generate, without evaluating data (`mgr glsl`).
    std::function<std::string(NodeContext&)> glsl = {};
    // Disk-cached types whose outputs share parts (a catalog and its maps): links outputs loaded
    // from the disk cache again; nothing means they are unusable and the node is evaluated.
    std::function<std::optional<Outputs>(Outputs)> restore = {};

    // nodes/<family>/<kind>.schema.json
    std::filesystem::path schemaFile() const;
    const OutputDecl* output(const std::string& port) const;
};

// The node's ports: its type's `ports` hook, else the fixed declarations.
NodePorts portsOf(const NodeSpec& node, const Scene& scene);

class NodeRegistry {
public:
    static NodeRegistry& instance();
    void add(NodeTypeDef def);
    const NodeTypeDef* find(const std::string& name) const;
    std::vector<std::string> names() const;

private:
    std::vector<NodeTypeDef> types_;
};

// Declared at namespace scope in a node's .cpp: `const NodeRegistration reg{NodeTypeDef{...}};`
struct NodeRegistration {
    explicit NodeRegistration(NodeTypeDef def) { NodeRegistry::instance().add(std::move(def)); }
};

}  // namespace mgr
