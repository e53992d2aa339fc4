#include "runtime/glsl/fragment_def.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <optional>
#include <sstream>

#include "runtime/engine/scene_error.h"
#include "runtime/engine/yaml_json.h"
#include "runtime/engine/value_type.h"
#include "runtime/model/volume.h"
#include "runtime/base/paths.h"
#include "runtime/base/text.h"

namespace mgr {

namespace fs = std::filesystem;

namespace {
constexpr const char* kOpen = "/*--- mgr-fragment";
constexpr const char* kClose = "---*/";

const std::vector<std::pair<Stage, const char*>>& stageNames()
{
    static const std::vector<std::pair<Stage, const char*>> names{
        {Stage::Warp, "warp"}, {Stage::Fetch, "fetch"}, {Stage::Attributes, "attributes"}, {Stage::Classify, "classify"},
        {Stage::Shade, "shade"}, {Stage::Composite, "composite"}};
    return names;
}

[[noreturn]] void fail(const fs::path& file, int line, const std::string& message)
{
    throw IoError(file.filename().string() + ":" + std::to_string(line) + ": " + message);
}

std::string scalar(const YAML::Node& node, const char* key)
{
    return node[key] && node[key].IsScalar() ? node[key].Scalar() : std::string();
}

// A YAML mapping whose order matters (ports and params follow the signature's order).
template <class T, class Read>
std::vector<T> readOrdered(const YAML::Node& node, const char* key, const fs::path& file, int headerLine, Read read)
{
    std::vector<T> out;
    const YAML::Node list = node[key];
    if (!list) return out;
    if (!list.IsMap()) fail(file, headerLine + list.Mark().line, std::string("'") + key + "' must be a mapping");
    for (const auto& item : list) {
        if (!item.second.IsMap())
            fail(file, headerLine + item.first.Mark().line, "'" + item.first.Scalar() + "' must be a mapping");
        out.push_back(read(item.first.Scalar(), item.second, headerLine + item.first.Mark().line));
    }
    return out;
}

FragmentPort readPort(const std::string& name, const YAML::Node& n, const fs::path& file, int line)
{
    FragmentPort p{name, scalar(n, "type"), scalar(n, "doc"), scalar(n, "builtin")};
    if (!isGlslValueType(p.type) && !p.isData())
        fail(file, line, "port '" + name + "': type '" + p.type + "' is neither a GLSL value type nor one of " +
                             join(valueTypeNames([](const ValueTypeDef& d) { return d.gpu.has_value(); }), ", "));
    return p;
}

FragmentParam readParam(const std::string& name, const YAML::Node& n, const fs::path& file, int line)
{
    FragmentParam p;
    p.name = name;
    p.type = scalar(n, "type");
    static const std::vector<std::string> types{"float", "int", "bool", "vec2", "vec3", "vec4", "color3", "color4", "transform"};
    if (std::find(types.begin(), types.end(), p.type) == types.end())
        fail(file, line, "param '" + name + "': type '" + p.type + "' is not one of " + join(types, ", "));
    if (!n["default"]) fail(file, line, "param '" + name + "' needs a default");
    p.defaultValue = yamlToJson(n["default"], file.string());
    if (n["min"]) p.min = n["min"].as<double>();
    if (n["max"]) p.max = n["max"].as<double>();
    p.ui = scalar(n, "ui");
    p.doc = scalar(n, "doc");
    return p;
}

// The parameter list of the first `void NAME (...)` in `body`, or nullopt.
std::optional<std::string> parameterList(const std::string& body, const std::string& name)
{
    auto blank = [&](size_t i) { return std::isspace(static_cast<unsigned char>(body[i])) != 0; };
    for (size_t at = body.find(name); at != std::string::npos; at = body.find(name, at + 1)) {
        size_t type = at;
        while (type > 0 && blank(type - 1)) --type;
        const bool afterVoid = type < at && type >= 4 && body.compare(type - 4, 4, "void") == 0 &&
                               (type == 4 || !isWord(body.substr(type - 5, 1)));
        size_t open = at + name.size();
        while (open < body.size() && blank(open)) ++open;
        if (!afterVoid || open >= body.size() || body[open] != '(') continue;
        const size_t close = body.find(')', open);
        if (close == std::string::npos) return std::nullopt;
        return body.substr(open + 1, close - open - 1);
    }
    return std::nullopt;
}

void readHeader(FragmentDef& d, const YAML::Node& header, const fs::path& file, int yamlLine)
{
    if (!header.IsMap()) fail(file, yamlLine, "the header is a mapping of name, stage, inputs, outputs and params");
    d.name = scalar(header, "name");
    if (d.name.empty()) fail(file, d.headerLine, "the header needs a 'name'");
    d.doc = scalar(header, "doc");
    const auto stage = stageFromName(scalar(header, "stage"));
    if (!stage) fail(file, d.headerLine, "stage '" + scalar(header, "stage") + "' is not one of warp, fetch, classify, shade, composite (ray samples) or attributes, shade, composite (surfaces)");
    d.stage = *stage;
    if (header["order"]) d.order = header["order"].as<int>();
    if (header["requires"])
        for (const auto& r : header["requires"]) d.libraries.push_back(r.Scalar());
    auto port = [&](const std::string& n, const YAML::Node& node, int line) { return readPort(n, node, file, line); };
    d.inputs = readOrdered<FragmentPort>(header, "inputs", file, yamlLine, port);
    if (header["same_grid"]) {
        if (!header["same_grid"].IsSequence()) fail(file, d.headerLine, "'same_grid' is a list of data inputs");
        for (const auto& n : header["same_grid"]) {
            const FragmentPort* in = n.IsScalar() ? d.input(n.Scalar()) : nullptr;
            if (!in || !in->isData()) fail(file, d.headerLine, "'same_grid' names '" + (n.IsScalar() ? n.Scalar() : "?") + "', which is no data input");
            d.sameGrid.push_back(n.Scalar());
        }
    }
    d.outputs = readOrdered<FragmentPort>(header, "outputs", file, yamlLine, port);
    d.params = readOrdered<FragmentParam>(header, "params", file, yamlLine,
                                          [&](const std::string& n, const YAML::Node& node, int line) {
                                              return readParam(n, node, file, line);
                                          });
    if (const YAML::Node reach = header["reach"]) {
        if (!reach.IsMap() || !reach["field"] || !reach["amount"]) fail(file, d.headerLine, "'reach' is {field: INPUT, amount: PARAM}");
        d.reachField = reach["field"].Scalar();
        d.reachAmount = reach["amount"].Scalar();
        const FragmentPort* in = d.input(d.reachField);
        const FragmentParam* amount = d.param(d.reachAmount);
        if (d.stage != Stage::Warp || !in || in->type != "field" || !amount || amount->type != "float")
            fail(file, d.headerLine, "'reach' belongs to a warp fragment and names its field input and a float param");
    }
    if (const YAML::Node outside = header["outside"]) {
        if (!outside.IsMap()) fail(file, d.headerLine, "'outside' is {OUTPUT: INPUT, ...}: what each output equals outside the node's regions");
        for (const auto& pair : outside) {
            const FragmentPort* out = d.output(pair.first.Scalar());
            const std::string value = pair.second.IsScalar() ? pair.second.Scalar() : "";
            const FragmentPort* in = d.input(value);
            if (!out || (value != "0" && (!in || in->isData() || in->type != out->type)))
                fail(file, d.headerLine, "'outside' maps '" + pair.first.Scalar() + "' to an input of its type: each key an output, each value a value input of the same GLSL type or 0");
            d.outside.emplace_back(out->name, value);
        }
        if (std::none_of(d.inputs.begin(), d.inputs.end(), [](const FragmentPort& p) { return p.builtin == "position"; }))
            fail(file, d.headerLine, "'outside' needs an input with 'builtin: position': the regions hold or not where it lies");
    }
    if (const YAML::Node region = header["region"]) {
        const auto text = [&](const char* key) { return region.IsMap() && region[key] && region[key].IsScalar() ? region[key].Scalar() : ""; };
        FragmentDef::Region r{text("map"), text("values"), 0, text("cap"), text("unless")};
        if (!r.cap.empty()) {
            const FragmentPort* cap = d.input(r.cap);
            const FragmentParam* unless = r.unless.empty() ? nullptr : d.param(r.unless);
            if (d.outside.empty() || !cap || cap->builtin != "cut_normal" || (!r.unless.empty() && (!unless || unless->type != "bool")))
                fail(file, d.headerLine, "'region: {cap: INPUT, unless: PARAM}' names the input with 'builtin: cut_normal' and a bool param, beside an 'outside'");
        } else {
            const FragmentPort* map = d.input(r.map);
            const FragmentParam* values = d.param(r.values);
            const bool numbers = values && (values->type == "int" || values->type == "float" || values->type.rfind("vec", 0) == 0);
            try {
                r.component = region.IsMap() && region["component"] ? region["component"].as<int>() : 0;
            } catch (const YAML::Exception&) {
                r.component = -1;
            }
            if (d.outside.empty() || !map || !map->isData() || !numbers || r.component < 0 || r.component > 3)
                fail(file, d.headerLine, "'region' is {map: DATA_INPUT, component: 0-3, values: PARAM} (an int or vector param), beside an 'outside'");
        }
        d.region = r;
    }
}

}  // namespace

const char* stageName(Stage stage)
{
    for (const auto& [s, name] : stageNames())
        if (s == stage) return name;
    return "?";
}

std::optional<Stage> stageFromName(const std::string& name)
{
    for (const auto& [s, n] : stageNames())
        if (name == n) return s;
    return std::nullopt;
}

bool isGlslValueType(const std::string& type)
{
    static const std::vector<std::string> types{"float", "int", "bool", "vec2", "vec3", "vec4", "ivec3", "mat3", "mat4"};
    return std::find(types.begin(), types.end(), type) != types.end();
}

const GpuBinding* gpuBindingOf(const std::string& dataType)
{
    const ValueTypeDef* def = ValueTypeRegistry::instance().find(dataType);
    return def && def->gpu ? &*def->gpu : nullptr;
}

bool FragmentPort::isData() const { return gpuBindingOf(type) != nullptr; }

std::string samplerFor(const std::string& dataType) { return gpuBindingOf(dataType)->sampler; }

std::string infoStructFor(const std::string& dataType) { return gpuBindingOf(dataType)->infoStruct; }

glm::mat4 textureTransform(const Json& value)
{
    auto vec3Of = [](const Json& v, double fill) {
        if (v.is_number()) return glm::dvec3(v.get<double>());
        glm::dvec3 out(fill);
        for (size_t i = 0; i < 3 && v.is_array() && i < v.size(); ++i) out[static_cast<int>(i)] = v[i].get<double>();
        return out;
    };
    if (value.contains("matrix")) {
        glm::mat4 m(1.0f);
        for (int row = 0; row < 4; ++row)
            for (int col = 0; col < 4; ++col) m[col][row] = value["matrix"][static_cast<size_t>(row)][static_cast<size_t>(col)].get<float>();
        return m;
    }
    const glm::dvec3 scale = value.contains("scale") ? vec3Of(value["scale"], 1.0) : glm::dvec3(1.0);
    const glm::dmat3 r = value.contains("rotate") ? rigidRotation(vec3Of(value["rotate"], 0.0)) : glm::dmat3(1.0);
    const glm::dvec3 t = value.contains("translate") ? vec3Of(value["translate"], 0.0) : glm::dvec3(0.0);
    glm::dmat4 m(r * glm::dmat3(scale.x, 0, 0, 0, scale.y, 0, 0, 0, scale.z));
    m[3] = glm::dvec4(t, 1.0);
    return glm::mat4(m);
}

std::string FragmentParam::glslType() const
{
    if (type == "color3") return "vec3";
    if (type == "color4") return "vec4";
    if (type == "transform") return "mat4";
    return type;
}

const FragmentPort* FragmentDef::input(const std::string& n) const
{
    for (const auto& p : inputs)
        if (p.name == n) return &p;
    return nullptr;
}

const FragmentPort* FragmentDef::output(const std::string& n) const
{
    for (const auto& p : outputs)
        if (p.name == n) return &p;
    return nullptr;
}

const FragmentParam* FragmentDef::param(const std::string& n) const
{
    for (const auto& p : params)
        if (p.name == n) return &p;
    return nullptr;
}

std::vector<std::string> FragmentDef::expectedSignature() const
{
    std::vector<std::string> out;
    for (const auto& in : inputs) {
        if (in.isData() && samplerFor(in.type).empty()) {
            out.push_back(infoStructFor(in.type) + " " + in.name);  // uniforms only (a plane)
        } else if (in.isData()) {
            out.push_back(samplerFor(in.type) + " " + in.name);
            out.push_back(infoStructFor(in.type) + " " + in.name + "_info");
        } else {
            out.push_back(in.type + " " + in.name);
        }
    }
    for (const auto& p : params) out.push_back(p.glslType() + " " + p.name);
    for (const auto& o : outputs) out.push_back("out " + o.type + " " + o.name);
    return out;
}

std::vector<std::string> FragmentDef::writtenSignature() const
{
    const auto parameters = parameterList(body, functionName());
    if (!parameters) return {};
    std::vector<std::string> out;
    const std::string list = collapseSpace(*parameters);
    if (list.empty() || list == "void") return out;
    for (const auto& part : split(list, ',')) {
        std::string p = collapseSpace(part);
        if (p.rfind("in ", 0) == 0) p.erase(0, 3);
        out.push_back(p);
    }
    return out;
}

FragmentDef FragmentDef::parseText(const std::string& text, const fs::path& file)
{
    const size_t open = text.find(kOpen);
    const size_t close = open == std::string::npos ? open : text.find(kClose, open);
    if (open == std::string::npos || close == std::string::npos)
        fail(file, 1, std::string("no header: a fragment starts with '") + kOpen + "' ... '" + kClose + "'");
    FragmentDef d;
    d.file = file;
    d.headerLine = lineOf(text, open);
    const size_t headerStart = text.find('\n', open) + 1;
    const int yamlLine = lineOf(text, headerStart);
    try {
        readHeader(d, readYaml(text.substr(headerStart, close - headerStart), file.string(), yamlLine), file, yamlLine);
    } catch (const SceneError& e) {
        fail(file, e.line() > 0 ? e.line() : d.headerLine, "malformed header: " + e.message());
    } catch (const YAML::Exception& e) {  // a value of the wrong kind: `order: [1]`
        fail(file, yamlLine + std::max(0, e.mark.line), "malformed header: " + e.msg);
    }
    const size_t bodyStart = close + std::strlen(kClose);
    d.body = text.substr(bodyStart);
    d.bodyLine = lineOf(text, bodyStart);
    const auto written = d.writtenSignature();
    if (written.empty() && d.body.find(d.functionName()) == std::string::npos)
        fail(file, d.bodyLine, "no function 'void " + d.functionName() + "(...)'");
    if (written != d.expectedSignature())
        fail(file, d.bodyLine, "the signature must follow the header: void " + d.functionName() + "(" +
                                   join(d.expectedSignature(), ", ") + ")");
    return d;
}

FragmentDef FragmentDef::parse(const fs::path& file)
{
    std::string text;
    try {
        text = readFile(file);
    } catch (const IoError&) {
        throw IoError("'" + file.string() + "': cannot open the fragment");
    }
    return parseText(text, file);
}

}  // namespace mgr
