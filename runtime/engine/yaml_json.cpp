#include "runtime/engine/yaml_json.h"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <yaml-cpp/depthguard.h>

#include "runtime/base/text.h"

namespace mgr {

namespace {

bool isNull(const std::string& s) { return s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL"; }

bool parseBool(const std::string& s, bool& out)
{
    if (s == "true" || s == "True" || s == "TRUE") return out = true, true;
    if (s == "false" || s == "False" || s == "FALSE") return out = false, true;
    return false;
}

Json scalarToJson(const YAML::Node& node)
{
    const std::string& text = node.Scalar();
    // yaml-cpp tags quoted (non-plain) scalars "!": they are strings whatever they look like.
    if (node.Tag() == "!") return text;
    if (isNull(text)) return nullptr;
    bool b = false;
    if (parseBool(text, b)) return b;
    if (isInteger(text)) {
        errno = 0;
        const long long v = std::strtoll(text.c_str(), nullptr, 10);
        if (errno == 0) return v;
        return std::strtod(text.c_str(), nullptr);
    }
    if (isHexInteger(text)) {
        errno = 0;
        const long long v = std::strtoll(text.c_str(), nullptr, 16);
        if (errno == 0) return v;
        return std::strtod(text.c_str(), nullptr);
    }
    if (isDecimal(text)) return std::strtod(text.c_str(), nullptr);
    if (text == ".inf" || text == "+.inf" || text == ".Inf") return std::numeric_limits<double>::infinity();
    if (text == "-.inf" || text == "-.Inf") return -std::numeric_limits<double>::infinity();
    if (text == ".nan" || text == ".NaN") return std::numeric_limits<double>::quiet_NaN();
    return text;
}

SourceMark shifted(const YAML::Mark& mark, const std::string& path, int firstLine)
{
    SourceMark m = toSourceMark(mark, path);
    if (m.line > 0) m.line += firstLine - 1;
    return m;
}

struct BoundsWalk {
    const std::string& path;
    int firstLine;
    size_t values = 0;
    std::vector<YAML::Node> open;  // the mappings and lists from the root down to here

    [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const
    {
        throw SceneError(shifted(node.Mark(), path, firstLine), "", "", message);
    }

    void visit(const YAML::Node& node)
    {
        if (++values > kMaxYamlValues)
            fail(node, "more than " + std::to_string(kMaxYamlValues) + " values once aliases are expanded");
        if (!node.IsMap() && !node.IsSequence()) return;
        for (const auto& o : open)
            if (o.is(node)) fail(node, "an alias refers to a mapping or list that contains it");
        if (static_cast<int>(open.size()) >= kMaxYamlDepth)
            fail(node, "nested deeper than " + std::to_string(kMaxYamlDepth) + " levels");
        open.push_back(node);
        for (const auto& item : node) {
            if (node.IsMap()) {
                visit(item.first);
                visit(item.second);
            } else {
                visit(item);
            }
        }
        open.pop_back();
    }
};

}  // namespace

void checkYamlBounds(const YAML::Node& root, const std::string& path, int firstLine)
{
    BoundsWalk walk{path, firstLine, 0, {}};
    walk.visit(root);
}

YAML::Node readYaml(const std::string& text, const std::string& path, int firstLine)
{
    if (text.size() > kMaxYamlBytes)
        throw SceneError({path, 0, 0}, "", "", "YAML of " + formatBytes(static_cast<double>(text.size())) + ": at most " +
                                                   formatBytes(static_cast<double>(kMaxYamlBytes)));
    YAML::Node root;
    try {
        root = YAML::Load(text);
    } catch (const YAML::DeepRecursion& e) {
        throw SceneError(shifted(e.mark, path, firstLine), "", "", "malformed YAML: nested too deeply");
    } catch (const YAML::Exception& e) {
        throw SceneError(shifted(e.mark, path, firstLine), "", "", "malformed YAML: " + e.msg);
    }
    checkYamlBounds(root, path, firstLine);
    return root;
}

SourceMark toSourceMark(const YAML::Mark& mark, const std::string& path)
{
    // yaml-cpp marks are 0-based; an unset mark is -1.
    if (mark.line < 0) return {path, 0, 0};
    return {path, mark.line + 1, mark.column + 1};
}

Json yamlToJson(const YAML::Node& node, const std::string& path)
{
    switch (node.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
        return nullptr;
    case YAML::NodeType::Scalar:
        return scalarToJson(node);
    case YAML::NodeType::Sequence: {
        Json out = Json::array();
        for (const auto& item : node) out.push_back(yamlToJson(item, path));
        return out;
    }
    case YAML::NodeType::Map: {
        Json out = Json::object();
        std::map<std::string, YAML::Mark> firstMarks;
        for (const auto& item : node) {
            if (!item.first.IsScalar())
                throw SceneError(toSourceMark(item.first.Mark(), path), "", "", "mapping keys must be plain names");
            const std::string key = item.first.Scalar();
            if (const auto first = firstMarks.find(key); first != firstMarks.end())
                throw SceneError(toSourceMark(item.first.Mark(), path), "", "",
                                 "duplicate key '" + key + "' (first at line " +
                                     std::to_string(first->second.line + 1) + ")");
            firstMarks[key] = item.first.Mark();
            out[key] = yamlToJson(item.second, path);
        }
        return out;
    }
    }
    return nullptr;
}

bool findYaml(const YAML::Node& root, const std::vector<std::string>& segments, YAML::Node& out)
{
    // yaml-cpp nodes are handles: `=` would overwrite the node's content, reset() rebinds.
    YAML::Node node = root;
    for (const std::string& segment : segments) {
        bool found = false;
        if (node.IsMap()) {
            for (const auto& item : node)
                if (item.first.IsScalar() && item.first.Scalar() == segment) {
                    node.reset(item.second);
                    found = true;
                    break;
                }
        } else if (node.IsSequence()) {
            char* end = nullptr;
            const long index = std::strtol(segment.c_str(), &end, 10);
            found = *end == '\0' && index >= 0 && static_cast<size_t>(index) < node.size();
            if (found) node.reset(node[index]);
        }
        if (!found) return false;
    }
    out.reset(node);
    return true;
}

SourceMark markAt(const YAML::Node& root, const std::vector<std::string>& segments, const std::string& path)
{
    YAML::Node deepest = root;
    for (size_t n = 1; n <= segments.size(); ++n) {
        YAML::Node node;
        if (!findYaml(root, {segments.begin(), segments.begin() + static_cast<long>(n)}, node)) break;
        deepest.reset(node);
    }
    return toSourceMark(deepest.Mark(), path);
}

const Json* jsonAt(const Json& root, const std::vector<std::string>& segments)
{
    const Json* node = &root;
    for (const std::string& segment : segments) {
        if (node->is_object()) {
            const auto it = node->find(segment);
            if (it == node->end()) return nullptr;
            node = &*it;
        } else if (node->is_array()) {
            char* end = nullptr;
            const long index = std::strtol(segment.c_str(), &end, 10);
            if (*end != '\0' || index < 0 || static_cast<size_t>(index) >= node->size()) return nullptr;
            node = &(*node)[static_cast<size_t>(index)];
        } else {
            return nullptr;
        }
    }
    return node;
}

}  // namespace mgr
