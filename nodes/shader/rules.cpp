// shader.rules: the seed's region rules as one generated classify fragment. The node writes the
// fragment's GLSL (header and function) from its rules, then builds it as shader.fragment
// would an inline fragment, so the compositors, the GLSL errors and the viewer treat it like
// any other fragment.
#include <algorithm>
#include <cctype>
#include <map>
#include <set>
#include <tuple>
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

// An image swap (the seed's Program 28): its look is another volume read at the same point.
bool imaged(const Json& rule) { return has(rule, "image"); }

// A rule whose look is a volume's value, windowed: a source or an image.
bool volumeLook(const Json& rule) { return sourced(rule) || imaged(rule); }
const Json& lookOf(const Json& rule) { return sourced(rule) ? rule["source"] : rule["image"]; }

// On surfaces, a source rule reads (u, v, t) from the mesh's own vertices (the seed's
// surface-only colour transfer, footnote 19) rather than from the catalog's x2u.
bool meshCoordinates(const Json& rule) { return sourced(rule) && rule["source"].value("coordinates", std::string("catalog")) == "mesh"; }

// What evaluate() learns of each volume look from its inputs: where a source rule's object
// lies in its source catalog's u2x images, whether the volume is colour (3 or 4 components:
// RGB(A) shown as it is, each channel windowed) and the window (given, or the volume's own).
struct VolumeMap {
    int column = 0, size = 0;
    bool colour = false;
    glm::dvec2 window{0.5, 1.0};  // centre, width
};

// A volume look's tint, RGBA (an RGB tint is opaque); white by default.
Json tintOf(const Json& rule)
{
    const Json& look = lookOf(rule);
    if (!has(look, "tint")) return Json::array({1.0, 1.0, 1.0, 1.0});
    Json tint = look["tint"];
    if (tint.size() == 3) tint.push_back(1.0);
    return tint;
}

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
std::string generatedSource(const NodeSpec& node, const Atlas& atlas, const std::vector<VolumeMap>& looks, bool surface)
{
    const Json& rules = rulesOf(node);
    const bool catalog = node.params.contains("x2u"), labels = node.params.contains("labels");
    bool anyModel = false, anySource = false, anyMesh = false;
    for (const Json& r : rules) {
        anyModel = anyModel || modelMapped(r);
        anySource = anySource || sourced(r);
        anyMesh = anyMesh || (surface && meshCoordinates(r));
    }
    const std::string name = functionName(node.id) + (surface ? "_surface" : "");
    std::ostringstream header, signature, body;
    header << "/*--- mgr-fragment\nname: " << name << "\ndoc: \"The region rules of node '" << node.id << "'.\"\nstage: " << (surface ? "attributes" : "classify") << "\n"
           << "requires: [volume" << (anySource ? ", u2x" : "") << "]\ninputs:\n  base: {type: vec4}\n";
    signature << "void mgr_" << name << "(vec4 base";
    if (catalog) header << "  x2u: {type: volume}\n", signature << ", sampler3D x2u, MgrVolume x2u_info";
    if (labels) header << "  labels: {type: labels}\n", signature << ", usampler3D labels, MgrVolume labels_info";
    if (atlas.texture) header << "  atlas: {type: texture3d}\n", signature << ", sampler3D atlas, MgrTexture atlas_info";
    for (size_t k = 0; k < rules.size(); ++k) {
        if (imaged(rules[k])) header << "  image_" << k << ": {type: volume}\n", signature << ", sampler3D image_" << k << ", MgrVolume image_" << k << "_info";
        if (sourced(rules[k]))
            for (const char* map : {"source_", "u2x_medial_", "u2x_boundary_"}) {
                const bool volume = map[0] == 's';
                header << "  " << map << k << ": {type: " << (volume ? "volume" : "image2d") << "}\n";
                signature << ", " << (volume ? "sampler3D " : "sampler2D ") << map << k << ", " << (volume ? "MgrVolume " : "MgrImage ") << map << k << "_info";
            }
    }
    header << "  position: {type: vec3, builtin: position}\n";
    signature << ", vec3 position";
    if (anyMesh) header << "  split: {type: vec3, builtin: split}\n", signature << ", vec3 split";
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
        if (volumeLook(rules[k])) {
            header << "  window_" << k << ": {type: vec2, default: [" << looks[k].window.x << ", " << looks[k].window.y << "]}\n";
            header << "  tint_" << k << ": {type: color4, default: " << tintOf(rules[k]).dump() << "}\n";
            signature << ", vec2 window_" << k << ", vec4 tint_" << k;
        }
    }
    const std::string output = surface ? "surface_color" : "color";  // as the node's port is named
    header << "outputs:\n  " << output << ": {type: vec4}\noutside: {" << output << ": base}\n---*/\n";
    // The surface's split builtin is (u, q, 0.5 +- t/2) (shaders/compositors/surface.vert.glsl),
    // interpolated without v's seam; back to (u, v, t).
    if (anyMesh)
        header << "vec3 mgr_rules_mesh_uvt(vec3 split)\n{\n    bool top = split.z >= 0.5;\n"
               << "    return vec3(split.x, top ? 0.5 * split.y : 1.0 - 0.5 * split.y, 2.0 * abs(split.z - 0.5));\n}\n";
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
        else if (volumeLook(r)) body << "        source = " << k_ << ";\n";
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
    // the source image's world; an image swap (Program 28): the other volume at the sample.
    // Either value is windowed, grey or colour, and tinted.
    for (size_t k = 0; k < rules.size(); ++k) {
        if (!volumeLook(rules[k])) continue;
        const std::string k_ = std::to_string(k), volume = (sourced(rules[k]) ? "source_" : "image_") + k_;
        body << "    if (source == " << k_ << ") {\n";
        if (sourced(rules[k])) {
            const std::string uvt = surface && meshCoordinates(rules[k]) ? "mgr_rules_mesh_uvt(split)" : "mgr_catalog_unsplit(uqs)";
            body << "        vec3 there = mgr_u2x(u2x_medial_" << k_ << ", u2x_boundary_" << k_ << ", u2x_medial_" << k_ << "_info, "
                 << looks[k].column << ".0, " << looks[k].size << ".0, " << uvt << ");\n";
        } else {
            body << "        vec3 there = position;\n";
        }
        body << "        vec4 value = textureLod(" << volume << ", mgr_volume_tex(" << volume << "_info, there), 0.0) * " << volume
             << "_info.scale + " << volume << "_info.offset;\n"
             << "        vec3 rgb = " << (looks[k].colour ? "value.rgb" : "vec3(value.r)") << ";\n"
             << "        texel = vec4(clamp((rgb - window_" << k_ << ".x) / window_" << k_ << ".y + 0.5, 0.0, 1.0), 1.0) * tint_" << k_ << ";\n    }\n";
    }
    body << "    " << output << " = vec4(mix(base.rgb, texel.rgb, amount * texel.a), alpha);\n}\n";
    return header.str() + signature.str() + body.str();
}

// Where the rules may hold: per rule, the box of its object's voxels in the catalog's x2u or
// of its label's voxels. Unknown (nullopt) at a dry run, with no data.
std::optional<std::vector<Box>> ruleRegions(const Json& rules, const Volume* x2u, const Volume* labels)
{
    std::set<int> objects, values;
    for (const Json& r : rules) (has(r, "object") ? objects : values).insert(r[has(r, "object") ? "object" : "label"].get<int>());
    if ((!objects.empty() && !x2u) || (!values.empty() && !labels)) return std::nullopt;
    std::vector<Box> regions;
    for (const auto& [set, volume, component] : {std::tuple{&objects, x2u, 3}, std::tuple{&values, labels, 0}}) {
        if (set->empty()) continue;
        const auto boxes = valueBoxes(*volume, component, *set);
        if (!boxes) return std::nullopt;
        regions.insert(regions.end(), boxes->begin(), boxes->end());
    }
    return regions;
}

// What shader.fragment would be given for the generated text: the references under `inputs`,
// the rules' values under `params`.
NodeSpec asFragmentNode(const NodeSpec& node, const Atlas& atlas, const std::vector<VolumeMap>& looks, bool surface)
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
        if (volumeLook(rules[k])) {
            params["window_" + n] = {looks[k].window.x, looks[k].window.y};
            params["tint_" + n] = tintOf(rules[k]);
        }
        if (imaged(rules[k])) inputs["image_" + n] = node.id + ".image_" + n;  // the node's own
        if (sourced(rules[k]))
            for (const char* map : {"source_", "u2x_medial_", "u2x_boundary_"}) inputs[map + n] = node.id + "." + map + n;
    }
    f.params = {{"type", "shader.fragment"}, {"source", generatedSource(node, atlas, looks, surface)}, {"inputs", inputs}, {"params", params}};
    return f;
}

NodePorts ports(const NodeSpec& node, const Scene&)
{
    NodePorts out;
    out.inputs.push_back({"base", {FragmentValue::kType}, Arity::One, "vec4"});
    out.inputs.push_back({"surface_base", {FragmentValue::kType}, Arity::Optional, "vec4"});
    out.inputs.push_back({"x2u", {Volume::kType, Catalog::kType}, Arity::Optional});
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
    for (size_t k = 0; rules && k < rules->size(); ++k)
        if ((*rules)[k].is_object() && (*rules)[k].contains("image"))
            out.inputs.push_back({"rules." + std::to_string(k) + ".image.volume", {Volume::kType}, Arity::One});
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
        if (int(has(r, "texture")) + int(has(r, "color")) + int(sourced(r)) + int(imaged(r)) != 1)
            throw c.error(at, "a rule gives one look: a texture, a color, a source or an image");
        if (sourced(r) && !has(r, "object"))
            throw c.error(at + ".source", "a source is read through the object's own (u, v, t): give the rule an object, not a label");
        if (has(r, "object") && !c.has("x2u")) throw c.error(at + ".object", "a rule on a catalog object needs the node's x2u (a catalog.scene node's x2u)");
        if (has(r, "label") && !c.has("labels")) throw c.error(at + ".label", "a rule on a label needs the node's labels (a label volume)");
        if (meshCoordinates(r) && !c.has("surface_base"))
            throw c.error(at + ".source.coordinates", "mesh coordinates are read on surfaces: the node needs a surface_base");
        if (modelMapped(r) && !has(r, "object"))
            throw c.error(at + ".mapping", "model mapping reads the object coordinates of a catalog object: give the rule an object, not a label");
    }
}

// A volume look's colour and window: an RGB(A) volume is colour; the window is the rule's, else
// the volume's own (from its file or node), else its range. A dry run has no volume yet.
VolumeMap volumeMapOf(const Json& look, const std::shared_ptr<const Volume>& volume)
{
    VolumeMap m;
    m.colour = volume && volume->components >= 3;
    if (has(look, "window")) m.window = {look["window"]["center"].get<double>(), look["window"]["width"].get<double>()};
    else if (volume && volume->window) m.window = {volume->window->center, volume->window->width};
    else if (volume && !volume->range.empty()) {
        double lo = volume->range[0].min, hi = volume->range[0].max;  // over the channels shown
        for (size_t ch = 1; m.colour && ch < std::min<size_t>(3, volume->range.size()); ++ch)
            lo = std::min(lo, volume->range[ch].min), hi = std::max(hi, volume->range[ch].max);
        if (hi > lo) m.window = {0.5 * (lo + hi), hi - lo};
    }
    return m;
}

// The source catalog's object a source rule reads through (its own number unless it names one).
const CatalogObject& sourceObject(NodeContext& c, size_t k, const Catalog& catalog)
{
    const Json& rule = rulesOf(c.node())[k];
    const int object = rule["source"].value("object", rule["object"].get<int>());
    const auto it = std::find_if(catalog.table.begin(), catalog.table.end(), [&](const CatalogObject& o) { return o.id == object; });
    if (it == catalog.table.end())
        throw c.error("rules." + std::to_string(k) + ".source", "the source catalog '" + rule["source"]["catalog"].get<std::string>() + "' has no object " +
                                                                    std::to_string(object) + " (it has " + std::to_string(catalog.table.size()) + ")");
    return *it;
}

// Colour transfer maps (u, v, t) of one object to the same (u, v, t) of another: both must be
// slabs or both tubes (the seed's precondition, L3869), and the target is known only when x2u
// is the catalog itself.
void checkTopology(NodeContext& c, size_t k, const Catalog* target, const CatalogObject& from)
{
    const Json& rule = rulesOf(c.node())[k];
    if (!target)
        throw c.error("x2u", "a source rule maps the target object's (u, v, t) to the source's: give x2u the target catalog itself ('" +
                                 c.text("x2u").substr(0, c.text("x2u").find('.')) + "', not its x2u), so its objects' kinds can be checked");
    const int object = rule["object"].get<int>();
    const auto it = std::find_if(target->table.begin(), target->table.end(), [&](const CatalogObject& o) { return o.id == object; });
    if (it == target->table.end())
        throw c.error("rules." + std::to_string(k) + ".object", "the catalog has no object " + std::to_string(object) + " (it has " +
                                                                    std::to_string(target->table.size()) + ")");
    if (it->kind != from.kind)
        throw c.error("rules." + std::to_string(k) + ".source",
                      "object " + std::to_string(object) + " ('" + it->name + "') is a " + medialKindName(it->kind) + " and the source's object " +
                          std::to_string(from.id) + " ('" + from.name + "') a " + medialKindName(from.kind) +
                          ": (u, v, t) of one topology mean nothing on the other");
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
    std::vector<VolumeMap> looks(rules.size());
    std::map<std::string, PortValuePtr> own;  // the generated fragment's inputs the node supplies
    bool surfaceNow = false;  // building the surface twin: its base is surface_base
    if (atlas.texture) own["atlas"] = atlas.texture;
    const auto target = c.has("x2u") ? std::dynamic_pointer_cast<const Catalog>(c.input("x2u")) : nullptr;
    if (target) own["x2u"] = target->x2u;  // the catalog itself: its x2u, and its table for the checks
    for (size_t k = 0; k < rules.size(); ++k) {
        if (!volumeLook(rules[k])) continue;
        const std::string n = std::to_string(k), at = "rules." + n + (sourced(rules[k]) ? ".source" : ".image");
        const PortValuePtr volume = c.input(at + ".volume");
        own[(sourced(rules[k]) ? "source_" : "image_") + n] = volume;
        looks[k] = volumeMapOf(lookOf(rules[k]), std::dynamic_pointer_cast<const Volume>(volume));
        if (!sourced(rules[k])) continue;
        const auto catalog = std::dynamic_pointer_cast<const Catalog>(c.input(at + ".catalog"));
        if (!catalog) {  // a dry run: placeholders, not a catalog
            own["u2x_medial_" + n] = own["u2x_boundary_" + n] = onePixel();
            looks[k].column = 0, looks[k].size = 1;
            continue;
        }
        const CatalogObject& from = sourceObject(c, k, *catalog);
        checkTopology(c, k, target.get(), from);
        looks[k].column = from.u2xColumn, looks[k].size = catalog->u2xSize;
        own["u2x_medial_" + n] = catalog->u2xMedial;
        own["u2x_boundary_" + n] = catalog->u2xBoundary;
    }
    const auto resolve = [&](const std::string& key) -> PortValuePtr {
        const std::string name = key.substr(std::string("inputs.").size());
        const auto it = own.find(name);
        return it != own.end() ? it->second : c.input(name == "base" && surfaceNow ? "surface_base" : name);
    };
    const auto labels = c.has("labels") ? std::dynamic_pointer_cast<const Volume>(c.input("labels")) : nullptr;
    const auto x2u = target ? target->x2u : c.has("x2u") ? std::dynamic_pointer_cast<const Volume>(c.input("x2u")) : nullptr;
    auto color = std::make_shared<FragmentValue>(*buildFragment(c.scene(), asFragmentNode(c.node(), atlas, looks, false), resolve));
    color->regions = ruleRegions(rules, x2u.get(), labels.get());
    Outputs out{{"color", color}};
    if (c.has("surface_base")) {
        surfaceNow = true;
        out["surface_color"] = buildFragment(c.scene(), asFragmentNode(c.node(), atlas, looks, true), resolve);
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
