// shader.rules: the seed's region rules as one generated classify fragment. The node writes the
// fragment's GLSL (header and function) from its rules, then builds it as shader.fragment
// would an inline fragment, so the compositors, the GLSL errors and the viewer treat it like
// any other fragment.
#include <cctype>
#include <sstream>

#include "nodes/shader/fragment.h"
#include "runtime/engine/node_context.h"
#include "runtime/glsl/fragment_value.h"
#include "runtime/glsl/program_builder.h"
#include "runtime/model/texture.h"
#include "runtime/model/volume.h"

namespace mgr {
namespace {

const Json& rulesOf(const NodeSpec& node) { return node.params.at("rules"); }

bool has(const Json& rule, const char* key) { return rule.contains(key) && !rule[key].is_null(); }

bool modelMapped(const Json& rule) { return rule.value("mapping", std::string("world")) == "model"; }

Json transformOf(const Json& rule)
{
    if (has(rule, "transform")) return rule["transform"];
    return modelMapped(rule) ? Json{{"scale", 1.0}} : Json{{"scale", 0.05}};
}

// A GLSL name from the node id.
std::string functionName(const std::string& id)
{
    std::string name = "rules_";
    for (char ch : id) name += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
    return name;
}

// The fragment's text: a header with the inputs and parameters the rules need, and a chain of
// if / else if, one per rule, the first region that holds winning.
std::string generatedSource(const NodeSpec& node)
{
    const Json& rules = rulesOf(node);
    const bool catalog = node.params.contains("x2u"), labels = node.params.contains("labels");
    const std::string name = functionName(node.id);
    std::ostringstream header, signature, body;
    header << "/*--- mgr-fragment\nname: " << name << "\ndoc: \"The region rules of node '" << node.id << "'.\"\nstage: classify\n"
           << "requires: [volume]\ninputs:\n  base: {type: vec4}\n";
    signature << "void mgr_" << name << "(vec4 base";
    if (catalog) header << "  x2u: {type: volume}\n", signature << ", sampler3D x2u, MgrVolume x2u_info";
    if (labels) header << "  labels: {type: labels}\n", signature << ", usampler3D labels, MgrVolume labels_info";
    for (size_t k = 0; k < rules.size(); ++k)
        if (has(rules[k], "texture"))
            header << "  texture_" << k << ": {type: texture3d}\n", signature << ", sampler3D texture_" << k << ", MgrTexture texture_" << k << "_info";
    header << "  position: {type: vec3, builtin: position}\nparams:\n";
    signature << ", vec3 position";
    for (size_t k = 0; k < rules.size(); ++k) {
        header << "  transform_" << k << ": {type: transform, default: " << transformOf(rules[k]).dump() << "}\n";
        header << "  amount_" << k << ": {type: float, default: " << rules[k].value("amount", 1.0) << "}\n";
        signature << ", mat4 transform_" << k << ", float amount_" << k;
        if (has(rules[k], "color")) {
            header << "  tint_" << k << ": {type: color4, default: " << rules[k]["color"].dump() << "}\n";
            signature << ", vec4 tint_" << k;
        }
        if (has(rules[k], "opacity")) {
            header << "  opacity_" << k << ": {type: float, default: " << rules[k]["opacity"].dump() << "}\n";
            signature << ", float opacity_" << k;
        }
    }
    header << "outputs:\n  color: {type: vec4}\n---*/\n";
    signature << ", out vec4 color)\n";
    body << "{\n    int object = 0;\n    float nearestT = 3.0;\n";
    if (catalog) body << "    mgr_catalog_nearest(x2u, x2u_info, position, object, nearestT);\n";
    body << "    bool inside = object > 0 && nearestT <= 1.0;\n";
    body << "    int label = " << (labels ? "mgr_labels_value(labels, labels_info, position)" : "0") << ";\n";
    body << "    color = base;\n    vec4 texel;\n";
    for (size_t k = 0; k < rules.size(); ++k) {
        const Json& r = rules[k];
        const std::string region = has(r, "object") ? "inside && object == " + std::to_string(r["object"].get<int>())
                                                    : "label == " + std::to_string(r["label"].get<int>());
        const std::string k_ = std::to_string(k);
        // The split coordinates are fetched only inside the rule's object.
        const std::string coords = modelMapped(r) ? "mgr_catalog_split_at(x2u, x2u_info, position)" : "position";
        body << "    " << (k ? "else if (" : "if (") << region << ") {\n";
        if (has(r, "texture")) body << "        texel = textureLod(texture_" << k_ << ", (transform_" << k_ << " * vec4(" << coords << ", 1.0)).xyz, 0.0);\n";
        else body << "        texel = tint_" << k_ << ";\n";
        const std::string alpha = has(r, "opacity") ? "opacity_" + k_ : "base.a";
        body << "        color = vec4(mix(base.rgb, texel.rgb, amount_" << k_ << " * texel.a), " << alpha << ");\n    }\n";
    }
    body << "}\n";
    return header.str() + signature.str() + body.str();
}

// What shader.fragment would be given for the generated text: the references under `inputs`,
// the rules' values under `params`.
NodeSpec asFragmentNode(const NodeSpec& node)
{
    NodeSpec f = node;
    const Json& rules = rulesOf(node);
    Json inputs = {{"base", node.params.at("base")}}, params = Json::object();
    for (const char* key : {"x2u", "labels"})
        if (node.params.contains(key)) inputs[key] = node.params.at(key);
    for (size_t k = 0; k < rules.size(); ++k) {
        const std::string n = std::to_string(k);
        if (has(rules[k], "texture")) inputs["texture_" + n] = rules[k]["texture"];
        params["transform_" + n] = transformOf(rules[k]);
        params["amount_" + n] = rules[k].value("amount", 1.0);
        if (has(rules[k], "color")) params["tint_" + n] = rules[k]["color"];
        if (has(rules[k], "opacity")) params["opacity_" + n] = rules[k]["opacity"];
    }
    f.params = {{"type", "shader.fragment"}, {"source", generatedSource(node)}, {"inputs", inputs}, {"params", params}};
    return f;
}

// The input keys of the scene's node for the generated fragment's inputs.
std::string sceneKey(const std::string& fragmentKey)
{
    const std::string name = fragmentKey.substr(std::string("inputs.").size());
    if (name.rfind("texture_", 0) == 0) return "rules." + name.substr(8) + ".texture";
    return name;
}

NodePorts ports(const NodeSpec& node, const Scene&)
{
    NodePorts out;
    out.inputs.push_back({"base", {FragmentValue::kType}, Arity::One, "vec4"});
    out.inputs.push_back({"x2u", {Volume::kType}, Arity::Optional});
    out.inputs.push_back({"labels", {Labels::kType}, Arity::Optional});
    const Json* rules = node.params.contains("rules") && node.params["rules"].is_array() ? &node.params["rules"] : nullptr;
    for (size_t k = 0; rules && k < rules->size(); ++k)
        if ((*rules)[k].is_object() && (*rules)[k].contains("texture"))
            out.inputs.push_back({"rules." + std::to_string(k) + ".texture", {Texture3D::kType}, Arity::One});
    out.outputs.push_back({"color", FragmentValue::kType, "the base where no rule holds, else the first rule's colour", "vec4"});
    return out;
}

void check(NodeContext& c)
{
    const Json& rules = rulesOf(c.node());
    for (size_t k = 0; k < rules.size(); ++k) {
        const Json& r = rules[k];
        const std::string at = "rules." + std::to_string(k);
        if (has(r, "texture") == has(r, "color")) throw c.error(at, "a rule gives a texture or a color (one of them)");
        if (has(r, "object") && !c.has("x2u")) throw c.error(at + ".object", "a rule on a catalog object needs the node's x2u (a catalog.scene node's x2u)");
        if (has(r, "label") && !c.has("labels")) throw c.error(at + ".label", "a rule on a label needs the node's labels (a label volume)");
        if (modelMapped(r) && !has(r, "object"))
            throw c.error(at + ".mapping", "model mapping reads the object coordinates of a catalog object: give the rule an object, not a label");
    }
}

Outputs evaluate(NodeContext& c)
{
    check(c);
    const NodeSpec fragmentNode = asFragmentNode(c.node());
    const auto f = buildFragment(c.scene(), fragmentNode, [&](const std::string& key) { return c.input(sceneKey(key)); });
    return {{"color", f}};
}

const NodeRegistration registration{NodeTypeDef{
    .name = "shader.rules",
    .doc = "Region rules: per catalog object or label, a solid texture in world or model space, or a colour; a base elsewhere.",
    .inputs = {},
    .outputs = {},
    .fileParams = {},
    .cache = CachePolicy::Memory,
    .dryRun = DryRun::Evaluate,
    .check = check,
    .evaluate = evaluate,
    .ports = ports,
    .schema = {},
    .implicitFiles = [](const NodeSpec&, const Scene&) {
        auto files = valueTypeDeclarations();
        files.push_back(shaderDir() / "lib" / "volume.glsl");
        return files;
    },
}};

}  // namespace
}  // namespace mgr
