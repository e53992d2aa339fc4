#pragma once
// A scene file as data: nodes with their parameters and where each was written. Loading
// validates the file and every node against their schemas; the graph is built from this.
#include <filesystem>
#include <string>
#include <vector>

#include "runtime/engine/node_type.h"
#include "runtime/engine/schema_registry.h"
#include "runtime/engine/yaml_json.h"

namespace mgr {

struct NodeSpec {
    std::string id;
    std::string type;
    const NodeTypeDef* def = nullptr;
    std::string schemaKey;
    YAML::Node yaml;  // the node's mapping, for marks
    Json params;      // the same mapping as JSON (with "type")
    SourceMark mark;  // of the node's id
};

// A parameter set from the command line: "--set ct.window.center=50".
struct Override {
    std::string text;
    std::string origin;  // "command line", "viewer"
    std::string nodeId;
    std::vector<std::string> path;
};

struct LoadOptions {
    std::vector<std::string> overrides;  // "node.param=value", value in YAML syntax
    std::vector<std::string> edits;      // the same, made in the viewer's panels (applied last)
    // Nodes added to the scene's, a YAML mapping "id: {type: ...}" (the viewer's slice
    // layouts); an id the scene has already is an error. Paths in them resolve as the scene's.
    std::string addedNodes;
};

class Scene {
public:
    std::string path;            // as the user gave it, used in messages
    std::filesystem::path dir;   // absolute folder that relative file paths resolve against
    YAML::Node root;
    Json document;
    std::vector<NodeSpec> nodes;  // in file order
    std::vector<Override> overrides;

    const NodeSpec* find(const std::string& id) const;
    std::vector<std::string> ids() const;
    // Where `field` (dotted) of a node was written: its YAML mark, or the --set that set it.
    SourceMark markOf(const NodeSpec& node, const std::string& field) const;
    SceneError error(const NodeSpec& node, const std::string& field, const std::string& message) const;
    const Json& output() const;
    // Where `field` (keys below "output") was written: the --set that set it, else the file.
    SourceMark outputMark(const std::vector<std::string>& field) const;
};

Scene loadScene(const std::filesystem::path& file, const LoadOptions& options, SchemaRegistry& schemas);
// The scene file's text with `edits` ("node.param=value") written into it: in place when each
// edit can be (only the edited values change; comments, key order and layout stay), else
// re-emitted by yaml-cpp, which keeps no comments. `inPlace` says which. Throws SceneError for
// malformed YAML or an edit naming no node.
std::string editedSceneText(const std::string& text, const std::string& path, const std::vector<std::string>& edits,
                            bool* inPlace = nullptr);
// `path` names the text in messages; `dir` is where relative file paths resolve.
// A scene holds at most this many nodes (docs/hardening.md).
constexpr size_t kMaxSceneNodes = 10000;

Scene parseScene(const std::string& text, const std::string& path, const std::filesystem::path& dir,
                 const LoadOptions& options, SchemaRegistry& schemas);

}  // namespace mgr
