// shader.fragment: a GLSL function for one ray-sample stage. Its ports and its schema come from
// the header of its .glsl file (or inline source), so a new look needs no C++.
#include "nodes/shader/fragment.h"

#include <climits>
#include <cmath>
#include <limits>
#include <sstream>

#include "runtime/glsl/fragment_cache.h"
#include "runtime/glsl/fragment_value.h"
#include "runtime/glsl/program_builder.h"
#include "runtime/engine/node_context.h"
#include "runtime/engine/value_type.h"
#include "runtime/model/volume.h"

namespace mgr {
namespace {

// yaml-cpp marks a block scalar at its indicator; its text starts on the next line.
SourceMark inlineSourceMark(const Scene& scene, const NodeSpec& node)
{
    SourceMark m = scene.markOf(node, "source");
    m.line += 1;
    return m;
}

std::shared_ptr<const FragmentDef> definition(const NodeSpec& node, const Scene& scene)
{
    const bool inlineSource = node.params.contains("source");
    const char* field = inlineSource ? "source" : "file";
    try {
        if (inlineSource) return cachedInlineFragment(node.params["source"].get<std::string>(), scene.path);
        const std::filesystem::path written = node.params.at("file").get<std::string>();
        return cachedFragment(written.is_absolute() ? written : (scene.dir / written).lexically_normal());
    } catch (const IoError& e) {
        throw scene.error(node, field, e.what());
    } catch (const Json::exception&) {
        throw scene.error(node, field, "expected a file name or GLSL text");
    }
}

// A data input takes its value type (registered under the header's name); a value input, fragments.
std::vector<PortType> accepted(const FragmentPort& p)
{
    if (p.isData()) return {*portTypeFromName(p.type)};
    return {FragmentValue::kType};
}

// `common`: the path of common.schema.json's $defs from where the schema lives.
Json paramSchema(const FragmentParam& p, const std::string& common)
{
    Json s;
    if (p.type == "float") s["type"] = "number";
    else if (p.type == "int") s["type"] = "integer";
    else if (p.type == "bool") s["type"] = "boolean";
    else if (p.type == "transform") s = {{"$ref", common + "texture_transform"}};
    else {
        const int n = p.type.back() - '0';  // vec2..vec4, color3, color4
        Json item = {{"type", "number"}};
        if (p.type.rfind("color", 0) == 0) item = {{"type", "number"}, {"minimum", 0}, {"maximum", 1}};
        s = {{"type", "array"}, {"items", item}, {"minItems", n}, {"maxItems", n}};
    }
    // A vector's bounds hold for each of its components.
    Json& bounded = s.contains("items") ? s["items"] : s;
    if (p.min) bounded["minimum"] = *p.min;
    if (p.max) bounded["maximum"] = *p.max;
    s["default"] = p.defaultValue;
    if (!p.doc.empty()) s["description"] = p.doc;
    if (!p.ui.empty()) s["x-mgr-ui"] = p.ui;  // the viewer's hint; validators ignore unknown keywords
    return s;
}

NodePorts ports(const NodeSpec& node, const Scene& scene)
{
    const auto def = definition(node, scene);
    NodePorts out;
    // A builtin input takes the compositor's builtin unless the scene wires it to a fragment
    // output (one warp's position into the next: chained fields).
    for (const auto& in : def->inputs)
        out.inputs.push_back({"inputs." + in.name, accepted(in), in.builtin.empty() ? Arity::One : Arity::Optional,
                              in.isData() ? "" : in.type});
    for (const auto& o : def->outputs) out.outputs.push_back({o.name, FragmentValue::kType, o.doc, o.type});
    return out;
}

Json schema(const NodeSpec& node, const Scene& scene) { return fragmentSchema(*definition(node, scene), false); }

// The shader libraries its function calls into (and the value types' declarations every program has).
std::vector<std::filesystem::path> libraries(const NodeSpec& node, const Scene& scene)
{
    std::vector<std::filesystem::path> files = valueTypeDeclarations();
    for (const auto& lib : definition(node, scene)->libraries) files.push_back(shaderDir() / "lib" / (lib + ".glsl"));
    return files;
}

// The header's same_grid inputs: one voxel grid, or an error at the second one's line.
void checkSameGrid(NodeContext& c, const FragmentValue& f)
{
    const Volume* first = nullptr;
    std::string firstName;
    for (const auto& name : f.def->sameGrid) {
        const auto* v = dynamic_cast<const Volume*>(f.inputs.at(name).data.get());
        if (!v) continue;
        if (!first) {
            first = v;
            firstName = name;
        } else if (!first->geometry.sameGrid(v->geometry)) {
            throw c.error("inputs." + name, "'" + c.text("inputs." + name) + "' is not on the grid of '" + c.text("inputs." + firstName) +
                                                "' (" + v->geometry.text() + " against " + first->geometry.text() + "); " + f.def->name +
                                                " needs them on one grid: resample one onto the other");
        }
    }
}

Outputs evaluate(NodeContext& c)
{
    const auto f = buildFragment(c.scene(), c.node(), [&](const std::string& key) { return c.input(key); });
    checkSameGrid(c, *f);
    Outputs out;
    for (const auto& o : f->def->outputs) out[o.name] = f;  // every output port is the same value
    return out;
}

const NodeRegistration registration{NodeTypeDef{
    .name = "shader.fragment",
    .doc = "A GLSL function for one ray-sample stage; ports and parameters from its header.",
    .inputs = {},
    .outputs = {},
    .fileParams = {"file"},
    .cache = CachePolicy::Memory,
    .dryRun = DryRun::Evaluate,  // data inputs are then null: enough to generate and compile
    .check = {},
    .evaluate = evaluate,
    .ports = ports,
    .schema = schema,
    .implicitFiles = libraries,
}};

}  // namespace

Json fragmentSchema(const FragmentDef& def, bool forFile)
{
    // Relative to where the schema lives: nodes/shader/ in memory, schemas/fragments/ on disk.
    const std::string common = forFile ? "../common.schema.json#/$defs/" : "../../schemas/common.schema.json#/$defs/";
    Json inputs = {{"type", "object"}, {"additionalProperties", false}, {"properties", Json::object()}};
    Json required = Json::array();
    for (const auto& in : def.inputs) {
        Json ref = {{"$ref", common + "node_ref"}};
        ref["description"] = in.type + (in.doc.empty() ? "" : ": " + in.doc) +
                             (in.builtin.empty() ? "" : " (default: the compositor's builtin '" + in.builtin + "')");
        inputs["properties"][in.name] = ref;
        if (in.builtin.empty()) required.push_back(in.name);
    }
    inputs["required"] = required;
    Json params = {{"type", "object"}, {"additionalProperties", false}, {"properties", Json::object()}};
    for (const auto& p : def.params) params["properties"][p.name] = paramSchema(p, common);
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

std::optional<std::vector<Box>> valueBoxes(const Volume& v, int component, const std::set<int>& values)
{
    constexpr int kLargest = 65535;
    if (component >= v.components || (!values.empty() && (*values.begin() < 0 || *values.rbegin() > kLargest))) return std::nullopt;
    std::vector<glm::ivec3> lo(kLargest + 1, glm::ivec3(INT_MAX)), hi(kLargest + 1, glm::ivec3(INT_MIN));
    bool unknown = false;  // a value the boxes cannot hold
    const glm::ivec3 n = v.geometry.size;
    visitScalar(v.scalar, [&](auto type) {
        using T = typename decltype(type)::type;
        const T* data = v.as<T>();
        size_t at = static_cast<size_t>(component);
        for (int k = 0; k < n.z; ++k)
            for (int j = 0; j < n.y; ++j)
                for (int i = 0; i < n.x; ++i, at += static_cast<size_t>(v.components)) {
                    const double value = static_cast<double>(data[at]);
                    if (value == 0) continue;
                    if (!(value > 0 && value <= kLargest && value == std::floor(value))) {
                        unknown = true;
                        continue;
                    }
                    const size_t slot = static_cast<size_t>(value);
                    lo[slot] = glm::min(lo[slot], glm::ivec3(i, j, k));
                    hi[slot] = glm::max(hi[slot], glm::ivec3(i, j, k));
                }
    });
    if (unknown && values.empty()) return std::nullopt;  // asked for every value, and one is beyond reach
    std::vector<Box> boxes;
    for (int value = 1; value <= kLargest; ++value) {
        const size_t slot = static_cast<size_t>(value);
        if (lo[slot].x > hi[slot].x || (!values.empty() && !values.count(value))) continue;
        const glm::dvec3 a = glm::dvec3(lo[slot]) - 0.55, b = glm::dvec3(hi[slot]) + 0.55;
        Box box{glm::dvec3(std::numeric_limits<double>::max()), glm::dvec3(-std::numeric_limits<double>::max())};
        for (int corner = 0; corner < 8; ++corner) {
            const glm::dvec3 w = v.geometry.indexToWorld({corner & 1 ? b.x : a.x, corner & 2 ? b.y : a.y, corner & 4 ? b.z : a.z});
            box.lo = glm::min(box.lo, w);
            box.hi = glm::max(box.hi, w);
        }
        boxes.push_back(box);
    }
    return boxes;
}

namespace {

// The param's nonzero values (an int, or a vector's components, rounded).
std::set<int> regionValues(const Json& value)
{
    std::set<int> values;
    const auto add = [&](const Json& x) {
        if (x.is_number() && std::lround(x.get<double>()) != 0) values.insert(static_cast<int>(std::lround(x.get<double>())));
    };
    if (value.is_array())
        for (const Json& x : value) add(x);
    else add(value);
    return values;
}

// A header `region`'s boxes from the map input's data; nullopt without data (a dry run).
std::optional<std::vector<Box>> headerRegions(const FragmentValue& f)
{
    const FragmentDef::Region& r = *f.def->region;
    if (!r.cap.empty()) return std::vector<Box>{};  // no boxes: the compositor knows where its caps are
    const auto* map = dynamic_cast<const Volume*>(f.inputs.at(r.map).data.get());
    if (!map) return std::nullopt;
    return valueBoxes(*map, r.component, regionValues(f.params.at(r.values)));
}

}  // namespace

std::shared_ptr<const FragmentValue> buildFragment(const Scene& scene, const NodeSpec& node, const InputResolver& resolve)
{
    auto f = std::make_shared<FragmentValue>();
    f->nodeId = node.id;
    f->def = definition(node, scene);
    f->mark = node.mark;
    f->scenePath = scene.path;
    if (node.params.contains("source")) f->sourceMark = inlineSourceMark(scene, node);
    const Json* params = jsonAt(node.params, {"params"});
    for (const auto& p : f->def->params)
        f->params[p.name] = params && params->contains(p.name) ? (*params)[p.name] : p.defaultValue;
    for (const auto& in : f->def->inputs) {
        FragmentBinding b;
        const std::string key = "inputs." + in.name;
        const bool wired = node.params.contains("inputs") && node.params["inputs"].contains(in.name);
        if (!in.builtin.empty() && !wired) {
            b.builtin = in.builtin;
        } else if (in.isData()) {
            b.data = resolve(key);
            b.reference = node.params["inputs"][in.name].get<std::string>();
        } else {
            b.fragment = std::dynamic_pointer_cast<const FragmentValue>(resolve(key));
            if (!b.fragment) throw RuntimeError("node '" + node.id + "': input '" + in.name + "' is not a fragment");
            b.port = splitReferencePort(node.params["inputs"][in.name].get<std::string>(), b.fragment->def->outputs.front().name);
        }
        f->inputs[in.name] = b;
    }
    if (f->def->region) f->regions = headerRegions(*f);
    return f;
}

}  // namespace mgr
