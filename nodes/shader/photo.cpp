// shader.photo: the seed's photo mapping (Programs 11 and 12, L3481-3727) as one generated
// classify fragment. Inside a region (a label, or an intensity range with a strong enough
// gradient) the sample takes its colour from photos through their cameras, blended by how
// squarely each camera sees the surface; elsewhere the base. Like shader.rules, the node writes
// the fragment's GLSL from its YAML (the cameras baked in as constants) and builds it as
// shader.fragment builds an inline fragment.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "nodes/shader/fragment.h"
#include "runtime/base/text.h"
#include "runtime/engine/node_context.h"
#include "runtime/glsl/fragment_value.h"
#include "runtime/glsl/program_builder.h"
#include "runtime/model/camera.h"
#include "runtime/model/texture.h"
#include "runtime/model/volume.h"

namespace mgr {
namespace {

const Json& photosOf(const NodeSpec& node) { return node.params.at("photos"); }

bool has(const Json& j, const char* key) { return j.is_object() && j.contains(key) && !j[key].is_null(); }

bool stacked(const Json& photo) { return has(photo, "stack"); }

// A stack entry whose time is the scene's (animated) rather than a fixed key.
bool followsScene(const Json& photo) { return stacked(photo) && has(photo, "time") && photo["time"].is_string(); }

bool bestOnly(const NodeSpec& node) { return node.params.value("blend", std::string("weighted")) == "best"; }

std::string functionName(const std::string& id)
{
    std::string name = "photo_";
    for (char ch : id) name += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
    return name;
}

std::string number(double v)
{
    std::ostringstream o;
    o.precision(9);
    o << v;
    std::string s = o.str();
    if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // a GLSL float literal
    return s;
}

std::string vec3Text(const glm::dvec3& v) { return "vec3(" + number(v.x) + ", " + number(v.y) + ", " + number(v.z) + ")"; }

std::string mat4Text(const glm::dmat4& m)  // column by column, as GLSL's constructor reads them
{
    std::string s = "mat4(";
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) s += number(m[c][r]) + (c == 3 && r == 3 ? ")" : ", ");
    return s;
}

// The cameras of the photos, in order; nullptr where there is none yet (never: camera nodes
// run in the dry pass too).
std::vector<std::shared_ptr<const PhotoCamera>> camerasOf(const NodeContext& c)
{
    std::vector<std::shared_ptr<const PhotoCamera>> cameras;
    for (size_t k = 0; k < photosOf(c.node()).size(); ++k)
        cameras.push_back(std::dynamic_pointer_cast<const PhotoCamera>(c.input("photos." + std::to_string(k) + ".camera")));
    return cameras;
}

// The GLSL that gives one photo's (p, q), whether the photo holds the point, and its weight:
// max(0, n . v), v toward the camera. A cylinder alone faces every point (weight 1, as Program
// 12 reads it whatever the gradient); among planar cameras it faces each point radially.
void writeProjection(std::ostream& body, const PhotoCamera& cam, bool cylinderAlone)
{
    if (cam.kind == CameraKind::Planar) {
        body << "        vec4 h = " << mat4Text(cam.photoFromWorld) << " * vec4(position, 1.0);\n"
             << "        vec2 pq = h.w > 0.0 ? h.xy / h.w : vec2(-1.0);\n"
             << "        float w = max(0.0, dot(n, " << vec3Text(-cam.forward) << "));\n";
        return;
    }
    const CylinderMap& m = cam.cylinder;
    // Eqn 7 by Program 12's branch, written as atan: theta in (-pi, pi], fract() folds it to [0, 1).
    body << "        vec3 d = position - " << vec3Text(m.origin) << ";\n"
         << "        float along = dot(d, " << vec3Text(m.axis) << ");\n"
         << "        vec2 xy = vec2(dot(d, " << vec3Text(m.reference) << "), dot(d, " << vec3Text(glm::cross(m.axis, m.reference)) << "));\n"
         << "        float rho = length(xy);\n"
         << "        float theta = rho > 1e-6 ? atan(xy.y, xy.x) : 0.0;\n"
         << "        vec2 pq = vec2(fract(theta * 0.159154943 + " << number(m.phi) << "), 0.5 - " << number(m.kappa) << " * along);\n";
    if (cylinderAlone) body << "        float w = 1.0;\n";
    else body << "        float w = rho > 1e-6 ? max(0.0, dot(n, (d - along * " << vec3Text(m.axis) << ") / rho)) : 0.0;\n";
}

// The texel of photo k at pq: a 2D photo, or a stack at its key (slice (key + 0.5) / N).
std::string texelOf(const Json& photo, size_t k)
{
    const std::string name = "photo_" + std::to_string(k);
    if (!stacked(photo)) return "textureLod(" + name + ", pq, 0.0).rgb";
    const std::string key = followsScene(photo) ? "time" : "time_" + std::to_string(k);
    return "textureLod(" + name + ", vec3(pq, (" + key + " + 0.5) / " + name + "_info.size.z), 0.0).rgb";
}

struct Generated {
    std::string header, signature, body;
};

void writeInputs(const NodeSpec& node, Generated& g)
{
    const Json& photos = photosOf(node);
    g.header += "inputs:\n  base: {type: vec4}\n  gradient: {type: vec3}\n";
    g.signature += "(vec4 base, vec3 gradient";
    if (has(node.params, "labels")) {
        g.header += "  labels: {type: labels}\n";
        g.signature += ", usampler3D labels, MgrVolume labels_info";
    } else {
        g.header += "  region: {type: volume}\n";
        g.signature += ", sampler3D region, MgrVolume region_info";
    }
    bool anyFollows = false;
    for (size_t k = 0; k < photos.size(); ++k) {
        const std::string n = "photo_" + std::to_string(k);
        const bool stack = stacked(photos[k]);
        g.header += "  " + n + ": {type: " + (stack ? "texture3d" : "image2d") + "}\n";
        g.signature += std::string(", ") + (stack ? "sampler3D " : "sampler2D ") + n + ", " + (stack ? "MgrTexture " : "MgrImage ") + n + "_info";
        anyFollows = anyFollows || followsScene(photos[k]);
    }
    g.header += "  position: {type: vec3, builtin: position}\n";
    g.signature += ", vec3 position";
    if (anyFollows) g.header += "  time: {type: float, builtin: time}\n", g.signature += ", float time";
}

void writeParams(const NodeSpec& node, Generated& g)
{
    const Json& photos = photosOf(node);
    g.header += "params:\n  amount: {type: float, default: " + number(node.params.value("amount", 1.0)) + ", min: 0.0, max: 1.0, ui: slider}\n";
    g.signature += ", float amount";
    if (has(node.params, "opacity")) {
        g.header += "  opacity: {type: float, default: " + number(node.params["opacity"].get<double>()) + ", min: 0.0}\n";
        g.signature += ", float opacity";
    }
    if (has(node.params, "threshold")) {
        const Json& t = node.params["threshold"];
        g.header += "  range: {type: vec2, default: [" + number(t["range"][0].get<double>()) + ", " + number(t["range"][1].get<double>()) + "]}\n";
        g.header += "  gradient_min: {type: float, default: " + number(t.value("gradient_min", 0.0)) + ", min: 0.0}\n";
        g.signature += ", vec2 range, float gradient_min";
    }
    for (size_t k = 0; k < photos.size(); ++k)
        if (stacked(photos[k]) && !followsScene(photos[k])) {
            g.header += "  time_" + std::to_string(k) + ": {type: float, default: " + number(photos[k]["time"].get<double>()) + ", min: 0.0, ui: slider}\n";
            g.signature += ", float time_" + std::to_string(k);
        }
    g.header += "outputs:\n  color: {type: vec4}\n---*/\n";
    g.signature += ", out vec4 color)\n";
}

void writeRegion(const NodeSpec& node, std::ostream& body)
{
    body << "{\n    color = base;\n";
    if (has(node.params, "labels")) {
        body << "    if (mgr_labels_value(labels, labels_info, position) != " << node.params["label"].get<int>() << ") return;\n";
    } else {
        body << "    float value = mgr_volume_value(region, region_info, position);\n"
             << "    if (!mgr_volume_inside(region_info, position) || value < range.x || value > range.y || length(gradient) < gradient_min) return;\n";
    }
    // The CT gradient points into the body: the outward normal is its opposite.
    body << "    float g = length(gradient);\n    vec3 n = g > 1e-6 ? -gradient / g : vec3(0.0);\n"
         << "    vec3 sum = vec3(0.0);\n    float total = 0.0;\n";
}

std::string generatedSource(const NodeSpec& node, const std::vector<std::shared_ptr<const PhotoCamera>>& cameras)
{
    const Json& photos = photosOf(node);
    const std::string name = functionName(node.id);
    Generated g;
    g.header = "/*--- mgr-fragment\nname: " + name + "\ndoc: \"The photo mapping of node '" + node.id + "'.\"\nstage: classify\nrequires: [volume]\n";
    g.signature = "void mgr_" + name;
    writeInputs(node, g);
    writeParams(node, g);
    bool anyPlanar = false;
    for (const auto& cam : cameras) anyPlanar = anyPlanar || (cam && cam->kind == CameraKind::Planar);
    const bool best = bestOnly(node);
    std::ostringstream body;
    writeRegion(node, body);
    for (size_t k = 0; k < photos.size(); ++k) {
        if (!cameras[k]) continue;
        body << "    {  // photo " << k << "\n";
        writeProjection(body, *cameras[k], !anyPlanar);
        body << "        if (w > 0.0 && all(greaterThanEqual(pq, vec2(0.0))) && all(lessThanEqual(pq, vec2(1.0)))) {\n";
        if (best) body << "            if (w > total) sum = " << texelOf(photos[k], k) << ", total = w;\n";
        else body << "            sum += w * " << texelOf(photos[k], k) << ";\n            total += w;\n";
        body << "        }\n    }\n";
    }
    // No photo holds the point, or every camera sees the surface from behind: the base.
    body << "    if (total <= 0.0) return;\n";
    body << "    color = vec4(mix(base.rgb, " << (best ? "sum" : "sum / total") << ", amount), " << (has(node.params, "opacity") ? "opacity" : "base.a") << ");\n}\n";
    return g.header + g.signature + body.str();
}

// The scene key each input of the generated fragment is wired from.
std::map<std::string, std::string> inputKeys(const NodeSpec& node)
{
    std::map<std::string, std::string> keys{{"base", "base"}, {"gradient", "gradient"}};
    if (has(node.params, "labels")) keys["labels"] = "labels";
    else keys["region"] = "threshold.volume";
    const Json& photos = photosOf(node);
    for (size_t k = 0; k < photos.size(); ++k)
        keys["photo_" + std::to_string(k)] = "photos." + std::to_string(k) + (stacked(photos[k]) ? ".stack" : ".image");
    return keys;
}

NodeSpec asFragmentNode(const NodeSpec& node, const std::vector<std::shared_ptr<const PhotoCamera>>& cameras)
{
    NodeSpec f = node;
    Json inputs = Json::object(), params = {{"amount", node.params.value("amount", 1.0)}};
    for (const auto& [name, key] : inputKeys(node)) inputs[name] = *jsonAt(node.params, split(key, '.'));
    if (has(node.params, "opacity")) params["opacity"] = node.params["opacity"];
    if (has(node.params, "threshold")) {
        params["range"] = node.params["threshold"]["range"];
        params["gradient_min"] = node.params["threshold"].value("gradient_min", 0.0);
    }
    const Json& photos = photosOf(node);
    for (size_t k = 0; k < photos.size(); ++k)
        if (stacked(photos[k]) && !followsScene(photos[k])) params["time_" + std::to_string(k)] = photos[k]["time"];
    f.params = {{"type", "shader.fragment"}, {"source", generatedSource(node, cameras)}, {"inputs", inputs}, {"params", params}};
    return f;
}

NodePorts ports(const NodeSpec& node, const Scene&)
{
    NodePorts out;
    out.inputs.push_back({"base", {FragmentValue::kType}, Arity::One, "vec4"});
    out.inputs.push_back({"gradient", {FragmentValue::kType}, Arity::One, "vec3"});
    out.inputs.push_back({"labels", {Labels::kType}, Arity::Optional});
    out.inputs.push_back({"threshold.volume", {Volume::kType}, Arity::Optional});
    const Json* photos = has(node.params, "photos") && node.params["photos"].is_array() ? &node.params["photos"] : nullptr;
    for (size_t k = 0; photos && k < photos->size(); ++k) {
        const std::string at = "photos." + std::to_string(k);
        out.inputs.push_back({at + ".camera", {PhotoCamera::kType}, Arity::One});
        if (has((*photos)[k], "image")) out.inputs.push_back({at + ".image", {Image2D::kType}, Arity::One});
        if (has((*photos)[k], "stack")) out.inputs.push_back({at + ".stack", {Texture3D::kType}, Arity::One});
    }
    out.outputs.push_back({"color", FragmentValue::kType, "the photos' colour inside the region, the base elsewhere", "vec4"});
    return out;
}

void check(NodeContext& c)
{
    const Json& photos = photosOf(c.node());
    for (size_t k = 0; k < photos.size(); ++k) {
        const std::string at = "photos." + std::to_string(k);
        if (stacked(photos[k]) && !has(photos[k], "time"))
            throw c.error(at + ".stack", "a stack of key photos needs a time: the key to show (0 is the first photo), or 'scene'");
        if (!stacked(photos[k]) && has(photos[k], "time"))
            throw c.error(at + ".time", "time picks a key photo of a stack: give the photo as 'stack' (a texture.stack node)");
    }
}

// Program 11's explicit region: some voxel must have the label, or the photo shows nowhere.
void checkLabel(const NodeContext& c, const Labels& labels)
{
    const int label = c.integer("label");
    for (std::size_t i = 0; i < labels.voxelCount(); ++i)
        if (static_cast<int>(labels.at(i)) == label) return;
    throw c.error("label", "a photo mapped to an empty label: no voxel of '" + c.text("labels") + "' has label " + std::to_string(label));
}

// The gradient magnitude (data units per mm) at voxel (i, j, k) by central differences, as
// image.gradient computes it (the magnitude does not depend on the grid's direction).
double gradientAt(const Volume& v, glm::ivec3 at)
{
    const glm::ivec3 n = v.geometry.size;
    glm::dvec3 g(0.0);
    for (int a = 0; a < 3; ++a) {
        glm::ivec3 lo = at, hi = at;
        lo[a] = std::max(0, at[a] - 1), hi[a] = std::min(n[a] - 1, at[a] + 1);
        if (hi[a] == lo[a]) continue;
        g[a] = (v.at(v.index(hi.x, hi.y, hi.z)) - v.at(v.index(lo.x, lo.y, lo.z))) / ((hi[a] - lo[a]) * v.geometry.spacing[a]);
    }
    return glm::length(g);
}

// Program 11's implicit region: some voxel in the range with a gradient of gradient_min or more.
void checkThreshold(const NodeContext& c, const Volume& v)
{
    const double lo = c.number("threshold.range.0"), hi = c.number("threshold.range.1"), gmin = c.number("threshold.gradient_min");
    const glm::ivec3 n = v.geometry.size;
    for (int k = 0; k < n.z; ++k)
        for (int j = 0; j < n.y; ++j)
            for (int i = 0; i < n.x; ++i) {
                const double value = v.at(v.index(i, j, k));
                if (value >= lo && value <= hi && gradientAt(v, {i, j, k}) >= gmin) return;
            }
    throw c.error("threshold", "a photo mapped to an empty region: no voxel of '" + c.text("threshold.volume") + "' lies in [" +
                                   std::to_string(lo) + ", " + std::to_string(hi) + "] with a gradient of at least " + std::to_string(gmin));
}

// Full alpha in the image's scalar type: the top of an integer type's range, 1 for floats.
void writeOpaque(ScalarType scalar, std::byte* to)
{
    if (scalar == ScalarType::U8) *to = std::byte{0xff};
    else if (scalar == ScalarType::U16) to[0] = to[1] = std::byte{0xff};
    else if (scalar == ScalarType::F32) *reinterpret_cast<float*>(to) = 1.0f;
    else if (scalar == ScalarType::F64) *reinterpret_cast<double*>(to) = 1.0;
}

// A grey (or grey and alpha) photo as RGBA: GL would upload one channel as red only.
PortValuePtr inColour(const PortValuePtr& value)
{
    const auto image = std::dynamic_pointer_cast<const Image2D>(value);
    if (!image || image->channels >= 3) return value;
    auto rgba = std::make_shared<Image2D>(*image);
    rgba->channels = 4;
    const std::size_t bytes = scalarSize(image->scalar), pixels = static_cast<std::size_t>(image->width) * image->height;
    rgba->data.resize(pixels * 4 * bytes);
    for (std::size_t i = 0; i < pixels; ++i) {
        const std::byte* from = image->data.data() + i * image->channels * bytes;
        std::byte* to = rgba->data.data() + i * 4 * bytes;
        for (int c = 0; c < 3; ++c) std::copy(from, from + bytes, to + c * bytes);
        if (image->channels == 2) std::copy(from + bytes, from + 2 * bytes, to + 3 * bytes);
        else writeOpaque(image->scalar, to + 3 * bytes);
    }
    return rgba;
}

Outputs evaluate(NodeContext& c)
{
    check(c);
    // A dry run (mgr validate) has no data: the regions are checked when they are read.
    if (c.has("labels")) {
        if (const auto labels = std::dynamic_pointer_cast<const Labels>(c.input("labels"))) checkLabel(c, *labels);
    } else if (const auto volume = std::dynamic_pointer_cast<const Volume>(c.input("threshold.volume"))) {
        checkThreshold(c, *volume);
    }
    const auto cameras = camerasOf(c);
    const auto keys = inputKeys(c.node());
    const auto resolve = [&c, &keys](const std::string& key) -> PortValuePtr {
        const auto it = keys.find(key.substr(std::string("inputs.").size()));
        return it == keys.end() ? nullptr : inColour(c.input(it->second));
    };
    return {{"color", buildFragment(c.scene(), asFragmentNode(c.node(), cameras), resolve)}};
}

const NodeRegistration registration{NodeTypeDef{
    .name = "shader.photo",
    .doc = "Photo mapping: inside a region (a label, or a threshold and gradient), photos through their cameras, blended by n . v; the base elsewhere.",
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
