#include "runtime/engine/editor_schema.h"

#include <fstream>

#include "runtime/base/paths.h"
#include "runtime/engine/node_type.h"
#include "runtime/engine/scene.h"

namespace mgr {

namespace {

Json readJson(const std::filesystem::path& file)
{
    std::ifstream in(file);
    if (!in) throw RuntimeError("cannot read the schema " + file.string());
    return Json::parse(in);
}

// Rewrites each $ref: "…common.schema.json#/$defs/x" to "#/$defs/x", and a schema's own
// "#/$defs/x" to "#/$defs/<owner>/$defs/x" (its definitions travel with it).
void rewriteRefs(Json& schema, const std::string& owner)
{
    if (schema.is_object()) {
        for (auto it = schema.begin(); it != schema.end(); ++it) {
            if (it.key() == "$ref" && it.value().is_string()) {
                std::string ref = it.value().get<std::string>();
                const size_t hash = ref.find('#');
                const std::string file = hash == std::string::npos ? ref : ref.substr(0, hash);
                const std::string pointer = hash == std::string::npos ? "" : ref.substr(hash + 1);
                if (file.find("common.schema.json") != std::string::npos) ref = "#" + pointer;
                else if (file.empty() && !owner.empty() && pointer.rfind("/$defs/", 0) == 0) ref = "#/$defs/" + owner + pointer;
                it.value() = ref;
            } else {
                rewriteRefs(it.value(), owner);
            }
        }
    } else if (schema.is_array()) {
        for (auto& item : schema) rewriteRefs(item, owner);
    }
}

// A node type's schema as an editor sees it: the hook's for a parameterless node, else the file.
Json nodeSchema(const NodeTypeDef& def)
{
    if (def.schema) {
        try {
            Scene empty;
            NodeSpec node;
            node.id = "node";
            node.type = def.name;
            node.def = &def;
            node.params = Json::object({{"type", def.name}});
            return def.schema(node, empty);
        } catch (const std::exception&) {
            // Hooks that need the node's files (a fragment's header): the file's schema.
        }
    }
    return readJson(def.schemaFile());
}

}  // namespace

Json editorSchema()
{
    Json out = readJson(schemaDir() / "scene.schema.json");
    rewriteRefs(out, "");
    out["title"] = "MGR scene (for editors)";
    Json defs = readJson(schemaDir() / "common.schema.json").value("$defs", Json::object());
    rewriteRefs(defs, "");
    const Json own = out.value("$defs", Json::object());  // the scene's own (cameras)
    for (const auto& [name, def] : own.items()) {
        if (defs.contains(name)) throw RuntimeError("the scene schema's $defs/" + name + " is common.schema.json's too");
        defs[name] = def;
    }
    Json types = Json::array(), choices = Json::array();
    for (const std::string& name : NodeRegistry::instance().names()) {
        Json schema = nodeSchema(*NodeRegistry::instance().find(name));
        rewriteRefs(schema, name);
        schema.erase("$schema");
        defs[name] = schema;
        types.push_back(name);
        choices.push_back({{"if", {{"properties", {{"type", {{"const", name}}}}}, {"required", {"type"}}}},
                           {"then", {{"$ref", "#/$defs/" + name}}}});
    }
    out["$defs"] = defs;
    Json& node = out["properties"]["nodes"]["additionalProperties"];
    node["properties"]["type"] = {{"enum", types}, {"description", "The node's type: its family and kind."}};
    node["allOf"] = choices;
    return out;
}

}  // namespace mgr
