// shader.rules: the seed's region rules as one generated classify fragment. The node writes the
// fragment's GLSL (header and function) from its rules, then builds it as shader.fragment
// would an inline fragment, so the compositors, the GLSL errors and the viewer treat it like
// any other fragment.
#include <algorithm>
#include <cctype>
#include <map>
#include <sstream>

#include "nodes/shader/fragment.h"
#include "runtime/engine/node_context.h"
#include "runtime/glsl/fragment_value.h"
#include "runtime/glsl/program_builder.h"
#include "runtime/model/catalog.h"
#include "runtime/model/texture.h"
#include "runtime/model/volume.h"

namespace mgr {
namespace {

const Json& rulesOf(const NodeSpec& node) { return node.params.at("rules"); }

bool has(const Json& rule, const char* key) { return rule.contains(key) && !rule[key].is_null(); }

bool modelMapped(const Json& rule) { return rule.value("mapping", std::string("world")) == "model"; }

// A model-to-model rule: its look is a source image read through a source catalog's u2x.
bool sourced(const Json& rule) { return has(rule, "source"); }

// Where each source rule's object lies in its source catalog's u2x images.
struct SourceMap {
    int column = 0, size = 0;
};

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

// The rules' textures packed into one: each texture (once, however many rules read it) in
// its own box along z, with a one-texel border that holds what its wrap mode puts beyond each
// face, so the GPU's trilinear filter inside a box is the texture's own. A sample then makes
// one fetch whichever rule holds (llvmpipe runs every branch, so one fetch per rule per sample
// was the rules' cost; docs/appearance.md).
struct Atlas {
    std::shared_ptr<Texture3D> texture;
    std::vector<int> box;           // per rule: its texture's box, or -1
    std::vector<glm::ivec3> start;  // per box: the texture's first texel in the atlas (past the border)
    std::vector<glm::ivec3> size;   // per box: the texture's size
    std::vector<Wrap> wrap;         // per box
};

int wrapTexel(int i, int n, Wrap wrap)
{
    if (wrap == Wrap::Clamp) return std::clamp(i, 0, n - 1);
    if (wrap == Wrap::Repeat) return ((i % n) + n) % n;
    const int m = ((i % (2 * n)) + 2 * n) % (2 * n);  // mirror: every other period reflected
    return m < n ? m : 2 * n - 1 - m;
}

Atlas packed(const std::vector<std::shared_ptr<const Texture3D>>& textures)
{
    Atlas a;
    std::vector<const Texture3D*> boxes;
    for (const auto& t : textures) {
        if (!t) {
            a.box.push_back(-1);
            continue;
        }
        const auto it = std::find(boxes.begin(), boxes.end(), t.get());
        a.box.push_back(static_cast<int>(it - boxes.begin()));
        if (it == boxes.end()) boxes.push_back(t.get());
    }
    glm::ivec3 extent(1, 1, 0);
    for (const Texture3D* t : boxes) {
        a.start.push_back({1, 1, extent.z + 1});
        a.size.push_back(t->size);
        a.wrap.push_back(t->wrap);
        extent = {std::max(extent.x, t->size.x + 2), std::max(extent.y, t->size.y + 2), extent.z + t->size.z + 2};
    }
    if (boxes.empty()) return a;
    a.texture = std::make_shared<Texture3D>(Texture3D::allocate(extent, Wrap::Clamp));
    for (size_t b = 0; b < boxes.size(); ++b) {
        const Texture3D& t = *boxes[b];
        for (int z = -1; z <= t.size.z; ++z)
            for (int y = -1; y <= t.size.y; ++y)
                for (int x = -1; x <= t.size.x; ++x)
                    a.texture->at(a.start[b].x + x, a.start[b].y + y, a.start[b].z + z) =
                        t.at(wrapTexel(x, t.size.x, t.wrap), wrapTexel(y, t.size.y, t.wrap), wrapTexel(z, t.size.z, t.wrap));
    }
    return a;
}

std::string vec3Text(glm::dvec3 v)
{
    std::ostringstream o;
    o.precision(9);
    o << "vec3(" << v.x << ", " << v.y << ", " << v.z << ")";
    return o.str();
}

// GLSL for texture coordinates wrapped into one period as the box's texture wraps them.
std::string wrapped(Wrap wrap)
{
    if (wrap == Wrap::Repeat) return "fract(pqs)";
    if (wrap == Wrap::Mirror) return "1.0 - abs(mod(pqs, 2.0) - 1.0)";
    return "clamp(pqs, 0.0, 1.0)";
}

// A 1 x 1 float RGBA image: what a dry run's source stands for.
std::shared_ptr<Image2D> onePixel()
{
    auto image = std::make_shared<Image2D>();
    image->width = image->height = 1;
    image->channels = 4;
    image->scalar = ScalarType::F32;
    image->data.resize(4 * sizeof(float));
    return image;
}

// The fragment's text: a header with the inputs and parameters the rules need; a chain of
// if / else if that finds the first rule whose region holds and picks its transform and look;
// then at most one fetch of the split coordinates and one of the atlas.
// `surface`: the attributes-stage twin for surfaces (shader.surface): the same rules, the region
// and the catalog read one grid voxel (its largest spacing) inside the surface along its outward
// normal, so that a boundary mesh lying on its object's edge counts as inside it.
std::string generatedSource(const NodeSpec& node, const Atlas& atlas, const std::vector<SourceMap>& sources, bool surface)
{
    const Json& rules = rulesOf(node);
    const bool catalog = node.params.contains("x2u"), labels = node.params.contains("labels");
    bool anyModel = false, anySource = false;
    for (const Json& r : rules) anyModel = anyModel || modelMapped(r), anySource = anySource || sourced(r);
    const std::string name = functionName(node.id) + (surface ? "_surface" : "");
    std::ostringstream header, signature, body;
    header << "/*--- mgr-fragment\nname: " << name << "\ndoc: \"The region rules of node '" << node.id << "'.\"\nstage: " << (surface ? "attributes" : "classify") << "\n"
           << "requires: [volume" << (anySource ? ", u2x" : "") << "]\ninputs:\n  base: {type: vec4}\n";
    signature << "void mgr_" << name << "(vec4 base";
    if (catalog) header << "  x2u: {type: volume}\n", signature << ", sampler3D x2u, MgrVolume x2u_info";
    if (labels) header << "  labels: {type: labels}\n", signature << ", usampler3D labels, MgrVolume labels_info";
    if (atlas.texture) header << "  atlas: {type: texture3d}\n", signature << ", sampler3D atlas, MgrTexture atlas_info";
    for (size_t k = 0; k < rules.size(); ++k)
        if (sourced(rules[k]))
            for (const char* map : {"source_", "u2x_medial_", "u2x_boundary_"}) {
                const bool volume = map[0] == 's';
                header << "  " << map << k << ": {type: " << (volume ? "volume" : "image2d") << "}\n";
                signature << ", " << (volume ? "sampler3D " : "sampler2D ") << map << k << ", " << (volume ? "MgrVolume " : "MgrImage ") << map << k << "_info";
            }
    header << "  position: {type: vec3, builtin: position}\n";
    signature << ", vec3 position";
    if (surface) header << "  normal: {type: vec3, builtin: normal}\n  facing: {type: float, builtin: facing}\n", signature << ", vec3 normal, float facing";
    header << "params:\n";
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
        if (sourced(rules[k])) {
            const Json& w = rules[k]["source"]["window"];
            header << "  window_" << k << ": {type: vec2, default: [" << w["center"].dump() << ", " << w["width"].dump() << "]}\n";
            signature << ", vec2 window_" << k;
        }
    }
    const std::string output = surface ? "surface_color" : "color";  // as the node's port is named
    header << "outputs:\n  " << output << ": {type: vec4}\n---*/\n";
    signature << ", out vec4 " << output << ")\n";
    body << "{\n    int object = 0;\n    float nearestT = 3.0;\n";
    if (surface) {
        const std::string grid = catalog ? "x2u_info" : labels ? "labels_info" : "";
        body << "    vec3 region = position" << (grid.empty() ? "" : " - max(" + grid + ".spacing.x, max(" + grid + ".spacing.y, " + grid + ".spacing.z)) * facing * normal") << ";\n";
    } else {
        body << "    vec3 region = position;\n";
    }
    if (catalog) body << "    mgr_catalog_nearest(x2u, x2u_info, region, object, nearestT);\n";
    body << "    bool inside = object > 0 && nearestT <= 1.0;\n";
    body << "    int label = " << (labels ? "mgr_labels_value(labels, labels_info, region)" : "0") << ";\n";
    body << "    " << output << " = base;\n"
         << "    int rule = -1;\n    bool model = false;\n    mat4 m = mat4(1.0);\n    vec4 texel = vec4(0.0);\n"
         << "    float amount = 0.0, alpha = base.a;\n    int box = -1, source = -1;\n";
    for (size_t k = 0; k < rules.size(); ++k) {
        const Json& r = rules[k];
        const std::string region = has(r, "object") ? "inside && object == " + std::to_string(r["object"].get<int>())
                                                    : "label == " + std::to_string(r["label"].get<int>());
        const std::string k_ = std::to_string(k);
        body << "    " << (k ? "else if (" : "if (") << region << ") {\n        rule = " << k_ << ";\n"
             << "        m = transform_" << k_ << ";\n        amount = amount_" << k_ << ";\n";
        if (modelMapped(r)) body << "        model = true;\n";
        if (atlas.box[k] >= 0) body << "        box = " << atlas.box[k] << ";\n";
        else if (sourced(r)) body << "        source = " << k_ << ";\n";
        else body << "        texel = tint_" << k_ << ";\n";
        if (has(r, "opacity")) body << "        alpha = opacity_" << k_ << ";\n";
        body << "    }\n";
    }
    body << "    if (rule < 0) return;\n";
    // One x2u fetch gives both the split coordinates (model mapping) and (u, v, t) (sources).
    if (anyModel || anySource) body << "    vec3 uqs = textureLod(x2u, mgr_volume_tex(x2u_info, region), 0.0).rgb;\n";
    if (!atlas.start.empty()) {
        // Texture coordinates, wrapped into one period, then into the box: texel i of the
        // texture is the atlas's texel start + i.
        const std::string coords = anyModel ? "model ? vec3(uqs.xy, 2.0 * uqs.z - 0.5) : position" : "position";
        body << "    if (box >= 0) {\n        vec3 pqs = (m * vec4(" << coords << ", 1.0)).xyz;\n        vec3 tex;\n";
        const glm::dvec3 extent(atlas.texture->size);
        for (size_t b = 0; b < atlas.start.size(); ++b)
            body << "        " << (b ? "else if" : "if") << " (box == " << b << ") tex = (" << vec3Text(glm::dvec3(atlas.start[b]) / extent)
                 << " + (" << wrapped(atlas.wrap[b]) << ") * " << vec3Text(glm::dvec3(atlas.size[b]) / extent) << ");\n";
        body << "        texel = textureLod(atlas, tex, 0.0);\n    }\n";
    }
    // Model to model (Program 13): the target's (u, v, t) through the source object's u2x to
    // the source image's world, its value there windowed to grey.
    for (size_t k = 0; k < rules.size(); ++k) {
        if (!sourced(rules[k])) continue;
        const std::string k_ = std::to_string(k);
        body << "    if (source == " << k_ << ") {\n"
             << "        vec3 there = mgr_u2x(u2x_medial_" << k_ << ", u2x_boundary_" << k_ << ", u2x_medial_" << k_ << "_info, "
             << sources[k].column << ".0, " << sources[k].size << ".0, mgr_catalog_unsplit(uqs));\n"
             << "        float value = mgr_volume_value(source_" << k_ << ", source_" << k_ << "_info, there);\n"
             << "        texel = vec4(vec3(clamp((value - window_" << k_ << ".x) / window_" << k_ << ".y + 0.5, 0.0, 1.0)), 1.0);\n    }\n";
    }
    body << "    " << output << " = vec4(mix(base.rgb, texel.rgb, amount * texel.a), alpha);\n}\n";
    return header.str() + signature.str() + body.str();
}

// What shader.fragment would be given for the generated text: the references under `inputs`,
// the rules' values under `params`.
NodeSpec asFragmentNode(const NodeSpec& node, const Atlas& atlas, const std::vector<SourceMap>& sources, bool surface)
{
    NodeSpec f = node;
    const Json& rules = rulesOf(node);
    Json inputs = {{"base", node.params.at(surface ? "surface_base" : "base")}}, params = Json::object();
    for (const char* key : {"x2u", "labels"})
        if (node.params.contains(key)) inputs[key] = node.params.at(key);
    if (atlas.texture) inputs["atlas"] = node.id + ".atlas";  // given by the node itself, not the scene
    for (size_t k = 0; k < rules.size(); ++k) {
        const std::string n = std::to_string(k);
        params["transform_" + n] = transformOf(rules[k]);
        params["amount_" + n] = rules[k].value("amount", 1.0);
        if (has(rules[k], "color")) params["tint_" + n] = rules[k]["color"];
        if (has(rules[k], "opacity")) params["opacity_" + n] = rules[k]["opacity"];
        if (sourced(rules[k])) {
            const Json& w = rules[k]["source"]["window"];
            params["window_" + n] = {w["center"], w["width"]};
            for (const char* map : {"source_", "u2x_medial_", "u2x_boundary_"}) inputs[map + n] = node.id + "." + map + n;  // the node's own
        }
    }
    f.params = {{"type", "shader.fragment"}, {"source", generatedSource(node, atlas, sources, surface)}, {"inputs", inputs}, {"params", params}};
    return f;
}

NodePorts ports(const NodeSpec& node, const Scene&)
{
    NodePorts out;
    out.inputs.push_back({"base", {FragmentValue::kType}, Arity::One, "vec4"});
    out.inputs.push_back({"surface_base", {FragmentValue::kType}, Arity::Optional, "vec4"});
    out.inputs.push_back({"x2u", {Volume::kType}, Arity::Optional});
    out.inputs.push_back({"labels", {Labels::kType}, Arity::Optional});
    const Json* rules = node.params.contains("rules") && node.params["rules"].is_array() ? &node.params["rules"] : nullptr;
    for (size_t k = 0; rules && k < rules->size(); ++k)
        if ((*rules)[k].is_object() && (*rules)[k].contains("texture"))
            out.inputs.push_back({"rules." + std::to_string(k) + ".texture", {Texture3D::kType}, Arity::One});
    for (size_t k = 0; rules && k < rules->size(); ++k)
        if ((*rules)[k].is_object() && (*rules)[k].contains("source")) {
            out.inputs.push_back({"rules." + std::to_string(k) + ".source.catalog", {Catalog::kType}, Arity::One});
            out.inputs.push_back({"rules." + std::to_string(k) + ".source.volume", {Volume::kType}, Arity::One});
        }
    out.outputs.push_back({"color", FragmentValue::kType, "the base where no rule holds, else the first rule's colour", "vec4"});
    if (node.params.contains("surface_base"))
        out.outputs.push_back({"surface_color", FragmentValue::kType, "the same rules on a surface: surface_base where none holds", "vec4"});
    return out;
}

void check(NodeContext& c)
{
    const Json& rules = rulesOf(c.node());
    for (size_t k = 0; k < rules.size(); ++k) {
        const Json& r = rules[k];
        const std::string at = "rules." + std::to_string(k);
        if (int(has(r, "texture")) + int(has(r, "color")) + int(sourced(r)) != 1)
            throw c.error(at, "a rule gives one look: a texture, a color or a source");
        if (sourced(r) && !has(r, "object"))
            throw c.error(at + ".source", "a source is read through the object's own (u, v, t): give the rule an object, not a label");
        if (has(r, "object") && !c.has("x2u")) throw c.error(at + ".object", "a rule on a catalog object needs the node's x2u (a catalog.scene node's x2u)");
        if (has(r, "label") && !c.has("labels")) throw c.error(at + ".label", "a rule on a label needs the node's labels (a label volume)");
        if (modelMapped(r) && !has(r, "object"))
            throw c.error(at + ".mapping", "model mapping reads the object coordinates of a catalog object: give the rule an object, not a label");
    }
}

Outputs evaluate(NodeContext& c)
{
    check(c);
    const Json& rules = rulesOf(c.node());
    std::vector<std::shared_ptr<const Texture3D>> textures;
    for (size_t k = 0; k < rules.size(); ++k) {
        if (!has(rules[k], "texture")) {
            textures.push_back(nullptr);
            continue;
        }
        auto t = std::dynamic_pointer_cast<const Texture3D>(c.input("rules." + std::to_string(k) + ".texture"));
        // A dry run (mgr check) hands placeholders, not texels: one texel stands in.
        textures.push_back(t ? t : std::make_shared<Texture3D>(Texture3D::allocate({1, 1, 1}, Wrap::Repeat)));
    }
    const Atlas atlas = packed(textures);
    std::vector<SourceMap> sources(rules.size());
    std::map<std::string, PortValuePtr> own;  // the generated fragment's inputs the node supplies
    bool surfaceNow = false;  // building the surface twin: its base is surface_base
    if (atlas.texture) own["atlas"] = atlas.texture;
    for (size_t k = 0; k < rules.size(); ++k) {
        if (!sourced(rules[k])) continue;
        const std::string at = "rules." + std::to_string(k) + ".source", n = std::to_string(k);
        own["source_" + n] = c.input(at + ".volume");
        const auto catalog = std::dynamic_pointer_cast<const Catalog>(c.input(at + ".catalog"));
        if (!catalog) {  // a dry run: placeholders, not a catalog
            own["u2x_medial_" + n] = own["u2x_boundary_" + n] = onePixel();
            sources[k] = {0, 1};
            continue;
        }
        const int object = rules[k]["source"].value("object", rules[k]["object"].get<int>());
        const auto it = std::find_if(catalog->table.begin(), catalog->table.end(), [&](const CatalogObject& o) { return o.id == object; });
        if (it == catalog->table.end())
            throw c.error(at, "the source catalog '" + rules[k]["source"]["catalog"].get<std::string>() + "' has no object " + std::to_string(object) +
                                  " (it has " + std::to_string(catalog->table.size()) + ")");
        sources[k] = {it->u2xColumn, catalog->u2xSize};
        own["u2x_medial_" + n] = catalog->u2xMedial;
        own["u2x_boundary_" + n] = catalog->u2xBoundary;
    }
    const auto resolve = [&](const std::string& key) -> PortValuePtr {
        const std::string name = key.substr(std::string("inputs.").size());
        const auto it = own.find(name);
        return it != own.end() ? it->second : c.input(name == "base" && surfaceNow ? "surface_base" : name);
    };
    Outputs out{{"color", buildFragment(c.scene(), asFragmentNode(c.node(), atlas, sources, false), resolve)}};
    if (c.has("surface_base")) {
        surfaceNow = true;
        out["surface_color"] = buildFragment(c.scene(), asFragmentNode(c.node(), atlas, sources, true), resolve);
    }
    return out;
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
        files.push_back(shaderDir() / "lib" / "u2x.glsl");
        return files;
    },
}};

}  // namespace
}  // namespace mgr
