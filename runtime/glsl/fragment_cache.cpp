#include "runtime/glsl/fragment_cache.h"

#include <map>
#include <mutex>

#include "runtime/base/hash.h"

namespace mgr {

namespace fs = std::filesystem;

namespace {
std::mutex mutex;
std::map<std::string, std::pair<std::uint64_t, std::shared_ptr<const FragmentDef>>> cache;

Json paramSchema(const FragmentParam& p)
{
    Json s;
    if (p.type == "float") s["type"] = "number";
    else if (p.type == "int") s["type"] = "integer";
    else if (p.type == "bool") s["type"] = "boolean";
    else {
        const int n = p.type.back() - '0';  // vec2..vec4, color3, color4
        Json item = {{"type", "number"}};
        if (p.type.rfind("color", 0) == 0) item = {{"type", "number"}, {"minimum", 0}, {"maximum", 1}};
        s = {{"type", "array"}, {"items", item}, {"minItems", n}, {"maxItems", n}};
    }
    if (p.min) s["minimum"] = *p.min;
    if (p.max) s["maximum"] = *p.max;
    s["default"] = p.defaultValue;
    if (!p.doc.empty()) s["description"] = p.doc;
    if (!p.ui.empty()) s["x-mgr-ui"] = p.ui;  // the viewer's hint; validators ignore unknown keywords
    return s;
}
}  // namespace

std::shared_ptr<const FragmentDef> cachedFragment(const fs::path& file)
{
    const std::uint64_t stamp = fileStamp(file);
    std::lock_guard<std::mutex> lock(mutex);
    auto& entry = cache[file.string()];
    if (!entry.second || entry.first != stamp) entry = {stamp, std::make_shared<FragmentDef>(FragmentDef::parse(file))};
    return entry.second;
}

std::shared_ptr<const FragmentDef> cachedInlineFragment(const std::string& text, const fs::path& name)
{
    const std::uint64_t key = Hasher().add(text).value();
    std::lock_guard<std::mutex> lock(mutex);
    auto& entry = cache["inline:" + hashHex(key) + ":" + name.string()];
    if (!entry.second) entry = {key, std::make_shared<FragmentDef>(FragmentDef::parseText(text, name))};
    return entry.second;
}

Json fragmentSchema(const FragmentDef& def, bool forFile)
{
    // Relative to where the schema lives: nodes/shader/ in memory, schemas/fragments/ on disk.
    const std::string common = forFile ? "../common.schema.json#/$defs/" : "../../schemas/common.schema.json#/$defs/";
    Json inputs = {{"type", "object"}, {"additionalProperties", false}, {"properties", Json::object()}};
    Json required = Json::array();
    for (const auto& in : def.inputs) {
        if (!in.builtin.empty()) continue;
        Json ref = {{"$ref", common + "node_ref"}};
        ref["description"] = in.type + (in.doc.empty() ? "" : ": " + in.doc);
        inputs["properties"][in.name] = ref;
        required.push_back(in.name);
    }
    inputs["required"] = required;
    Json params = {{"type", "object"}, {"additionalProperties", false}, {"properties", Json::object()}};
    for (const auto& p : def.params) params["properties"][p.name] = paramSchema(p);
    Json file = {{"$ref", common + "file"}};
    if (forFile) file = {{"type", "string"}, {"pattern", "fragments/" + def.name + "\\.glsl$"}};
    Json s = {{"$schema", "http://json-schema.org/draft-07/schema#"},
              {"title", "shader.fragment: " + def.name},
              {"description", def.doc},
              {"type", "object"},
              {"additionalProperties", false},
              {"required", required.empty() ? Json::array({"type"}) : Json::array({"type", "inputs"})},
              {"properties",
               {{"type", {{"const", "shader.fragment"}}},
                {"doc", {{"type", "string"}}},
                {"file", file},
                {"source", {{"type", "string"}}},
                {"inputs", inputs},
                {"params", params}}}};
    return s;
}

}  // namespace mgr
