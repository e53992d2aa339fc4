#include "runtime/engine/scene.h"
#include "runtime/engine/scene_patch.h"

#include <fstream>
#include <sstream>

#include "runtime/base/paths.h"
#include "runtime/base/text.h"

namespace mgr {

namespace fs = std::filesystem;

const NodeSpec* Scene::find(const std::string& id) const
{
    for (const auto& n : nodes)
        if (n.id == id) return &n;
    return nullptr;
}

std::vector<std::string> Scene::ids() const
{
    std::vector<std::string> out;
    for (const auto& n : nodes) out.push_back(n.id);
    return out;
}

namespace {
bool isPrefix(const std::vector<std::string>& prefix, const std::vector<std::string>& path)
{
    return prefix.size() <= path.size() && std::equal(prefix.begin(), prefix.end(), path.begin());
}

SourceMark overrideMark(const std::string& origin, const std::string& text) { return {origin + " (--set " + text + ")", 0, 0}; }
}  // namespace

SourceMark Scene::markOf(const NodeSpec& node, const std::string& field) const
{
    const std::vector<std::string> path = field.empty() ? std::vector<std::string>{} : split(field, '.');
    for (const auto& o : overrides)
        if (o.nodeId == node.id && (isPrefix(o.path, path) || isPrefix(path, o.path))) return overrideMark(o.origin, o.text);
    if (path.empty()) return node.mark;
    return markAt(node.yaml, path, this->path);
}

SceneError Scene::error(const NodeSpec& node, const std::string& field, const std::string& message) const
{
    return SceneError(markOf(node, field), node.id, field, message);
}

SourceMark Scene::outputMark(const std::vector<std::string>& field) const
{
    // The output block's keys a --set (or a viewer edit) wrote: blame that, not the file.
    for (const auto& o : overrides)
        if (o.nodeId == "output" && (isPrefix(o.path, field) || isPrefix(field, o.path))) return overrideMark(o.origin, o.text);
    std::vector<std::string> full{"output"};
    full.insert(full.end(), field.begin(), field.end());
    return markAt(root, full, path);
}

const Json& Scene::output() const
{
    static const Json empty = Json::object();
    const auto it = document.find("output");
    return it == document.end() ? empty : *it;
}

namespace {

Override parseOverride(const std::string& text, const std::string& origin, YAML::Node& root)
{
    const SourceMark mark = overrideMark(origin, text);
    const size_t eq = text.find('=');
    if (eq == std::string::npos || eq == 0)
        throw SceneError(mark, "", "", "expected node.param=value");
    Override o;
    o.text = text;
    o.origin = origin;
    const auto keys = split(text.substr(0, eq), '.');
    o.nodeId = keys.front();
    o.path.assign(keys.begin() + 1, keys.end());
    if (o.path.empty()) throw SceneError(mark, o.nodeId, "", "expected node.param=value, with a parameter name");
    if (o.path.size() > 16) throw SceneError(mark, o.nodeId, "", "a parameter path of at most 16 names");
    YAML::Node value;
    try {
        value = readYaml(text.substr(eq + 1), mark.path);
    } catch (const SceneError& e) {
        throw SceneError(mark, o.nodeId, join(o.path, "."), "malformed value: " + e.message());
    }
    YAML::Node nodes = root["nodes"];
    // "output.camera.azimuth=30" sets the output block, unless a node is called "output".
    const bool outputBlock = o.nodeId == "output" && !(nodes.IsMap() && nodes["output"].IsMap());
    if (!outputBlock && (!nodes.IsMap() || !nodes[o.nodeId].IsMap())) {
        std::vector<std::string> ids;
        if (nodes.IsMap())
            for (const auto& n : nodes) ids.push_back(n.first.Scalar());
        throw SceneError(mark, o.nodeId, "", "no such node" + didYouMean(o.nodeId, ids));
    }
    // Walk down, creating mappings as needed; yaml-cpp's operator[] on a non-const node inserts.
    if (outputBlock && !root["output"].IsMap()) root["output"] = YAML::Node(YAML::NodeType::Map);
    YAML::Node cursor = outputBlock ? root["output"] : nodes[o.nodeId];
    for (size_t i = 0; i + 1 < o.path.size(); ++i) {
        YAML::Node next = cursor[o.path[i]];
        if (!next.IsMap()) next = YAML::Node(YAML::NodeType::Map);
        cursor.reset(next);
    }
    cursor[o.path.back()] = value;
    return o;
}

YAML::Node parseYaml(const std::string& text, const std::string& path)
{
    YAML::Node root = readYaml(text, path);
    if (!root.IsMap())
        throw SceneError(toSourceMark(root.Mark(), path), "", "", "a scene is a mapping with 'mgr: 1' and 'nodes:'");
    return root;
}

void addNodes(YAML::Node& root, const std::string& text)
{
    const std::string origin = "viewer layout";
    const YAML::Node added = readYaml(text, origin);
    if (!added.IsMap()) throw SceneError({origin, 1, 1}, "", "", "added nodes are a mapping of ids to nodes");
    YAML::Node nodes = root["nodes"];
    if (!nodes.IsMap()) return;  // the schema reports the scene's own problem
    for (const auto& item : added) {
        const std::string id = item.first.Scalar();
        if (nodes[id].IsDefined())
            throw SceneError(toSourceMark(item.first.Mark(), origin), id, "", "the scene has a node '" + id + "' already");
        nodes[id] = item.second;
    }
}

SceneError schemaError(const Scene& scene, const NodeSpec* node, const SchemaProblem& p,
                       const std::vector<std::string>& prefix)
{
    std::vector<std::string> full = prefix;
    full.insert(full.end(), p.path.begin(), p.path.end());
    if (node) return scene.error(*node, join(p.path, "."), p.message);
    std::string nodeId;
    std::string field = join(full, ".");
    if (full.size() >= 2 && full[0] == "nodes") {
        nodeId = full[1];
        field = join({full.begin() + 2, full.end()}, ".");
    }
    if (!full.empty() && full[0] == "output")
        return SceneError(scene.outputMark({full.begin() + 1, full.end()}), nodeId, field, p.message);
    return SceneError(markAt(scene.root, full, scene.path), nodeId, field, p.message);
}

// Ids become GLSL identifiers and appear in every message: keep them to [a-z_][a-z0-9_]*.
void checkNodeIds(const Scene& scene)
{
    YAML::Node nodes;
    if (!findYaml(scene.root, {"nodes"}, nodes) || !nodes.IsMap()) return;  // the schema reports it
    if (nodes.size() > kMaxSceneNodes)
        throw SceneError(toSourceMark(nodes.Mark(), scene.path), "", "",
                         std::to_string(nodes.size()) + " nodes: a scene has at most " + std::to_string(kMaxSceneNodes));
    for (const auto& item : nodes) {
        const std::string id = item.first.Scalar();
        if (!isIdentifier(id))
            throw SceneError(toSourceMark(item.first.Mark(), scene.path), "", "",
                             "node id '" + id + "': use lowercase letters, digits and '_', starting with a letter or '_'");
    }
}

void bindNodeTypes(Scene& scene, SchemaRegistry& schemas)
{
    const Json& nodes = scene.document["nodes"];
    YAML::Node yamlNodes;
    findYaml(scene.root, {"nodes"}, yamlNodes);  // the scene schema made sure it is a mapping
    for (const auto& item : yamlNodes) {
        NodeSpec spec;
        spec.id = item.first.Scalar();
        spec.mark = toSourceMark(item.first.Mark(), scene.path);
        spec.yaml = item.second;
        spec.params = nodes.at(spec.id);
        spec.type = spec.params.at("type").get<std::string>();
        spec.def = NodeRegistry::instance().find(spec.type);
        if (!spec.def) {
            const auto names = NodeRegistry::instance().names();
            throw SceneError(markAt(spec.yaml, {"type"}, scene.path), spec.id, "type",
                             "unknown node type '" + spec.type + "'" + didYouMean(spec.type, names));
        }
        scene.nodes.push_back(std::move(spec));
        NodeSpec& bound = scene.nodes.back();
        bound.schemaKey = bound.def->schema
                              ? schemas.add(scene.path + "#" + bound.id, bound.def->schema(bound, scene),
                                            bound.def->schemaFile().parent_path())
                              : schemas.load(bound.def->schemaFile());
    }
}

}  // namespace

Scene parseScene(const std::string& text, const std::string& path, const fs::path& dir, const LoadOptions& options,
                 SchemaRegistry& schemas)
{
    Scene scene;
    scene.path = path;
    scene.dir = fs::absolute(dir);
    scene.root = parseYaml(text, path);
    if (!options.addedNodes.empty()) addNodes(scene.root, options.addedNodes);
    for (const auto& o : options.overrides) scene.overrides.push_back(parseOverride(o, "command line", scene.root));
    for (const auto& o : options.edits) scene.overrides.push_back(parseOverride(o, "viewer", scene.root));
    if (!scene.overrides.empty()) checkYamlBounds(scene.root, path);  // an override may alias into itself
    scene.document = yamlToJson(scene.root, path);

    checkNodeIds(scene);
    const std::string& sceneSchema = schemas.load(schemaDir() / "scene.schema.json");
    if (const auto problems = schemas.validate(sceneSchema, scene.document); !problems.empty())
        throw schemaError(scene, nullptr, problems.front(), {});

    bindNodeTypes(scene, schemas);
    for (const NodeSpec& node : scene.nodes)
        if (const auto problems = schemas.validate(node.schemaKey, node.params); !problems.empty())
            throw schemaError(scene, &node, problems.front(), {});
    return scene;
}

Scene loadScene(const fs::path& file, const LoadOptions& options, SchemaRegistry& schemas)
{
    std::string text;
    try {
        text = readFile(file);
    } catch (const IoError& e) {
        throw SceneError({file.string(), 0, 0}, "", "", std::string("cannot open scene file: ") + e.what());
    }
    return parseScene(text, file.string(), file.parent_path().empty() ? fs::path(".") : file.parent_path(), options, schemas);
}

std::string editedSceneText(const std::string& text, const std::string& path, const std::vector<std::string>& edits,
                            bool* inPlace)
{
    YAML::Node root = parseYaml(text, path);
    for (const auto& e : edits) parseOverride(e, "viewer", root);
    // Written into the text when that gives exactly the scene the edits make; else re-emitted.
    const Json expected = yamlToJson(root, path);
    if (const auto patched = patchSceneText(text, path, edits)) {
        try {
            if (yamlToJson(parseYaml(*patched, path), path) == expected) {
                if (inPlace) *inPlace = true;
                return *patched;
            }
        } catch (const SceneError&) {
        }
    }
    if (inPlace) *inPlace = false;
    YAML::Emitter out;
    out << root;
    return std::string(out.c_str()) + "\n";
}

}  // namespace mgr
