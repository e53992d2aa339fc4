#include "runtime/engine/scene_patch.h"

#include <cctype>

#include <yaml-cpp/yaml.h>

#include "runtime/base/text.h"
#include "runtime/engine/yaml_json.h"

namespace mgr {

namespace {

using Pos = std::size_t;

bool space(char c) { return c == ' ' || c == '\t'; }

Pos lineStart(const std::string& t, Pos at) { return at == 0 ? 0 : t.rfind('\n', at - 1) + 1; }

// Past the closing quote of the scalar that starts at `begin`.
std::optional<Pos> quotedEnd(const std::string& t, Pos begin)
{
    const char quote = t[begin];
    for (Pos i = begin + 1; i < t.size(); ++i) {
        if (quote == '"' && t[i] == '\\') ++i;
        else if (t[i] == quote) {
            if (quote == '\'' && i + 1 < t.size() && t[i + 1] == '\'') ++i;  // '' is a quote inside
            else return i + 1;
        }
    }
    return std::nullopt;
}

// Past the bracket that closes the flow collection starting at `begin`.
std::optional<Pos> flowEnd(const std::string& t, Pos begin)
{
    int depth = 0;
    for (Pos i = begin; i < t.size(); ++i) {
        const char c = t[i];
        if (c == '"' || c == '\'') {
            const auto end = quotedEnd(t, i);
            if (!end) return std::nullopt;
            i = *end - 1;
        } else if (c == '#' && (i == 0 || std::isspace(static_cast<unsigned char>(t[i - 1])))) {
            i = t.find('\n', i);
            if (i == std::string::npos) return std::nullopt;
        } else if (c == '[' || c == '{') {
            ++depth;
        } else if (c == ']' || c == '}') {
            if (--depth == 0) return i + 1;
        }
    }
    return std::nullopt;
}

// A plain scalar ends at the line's end, a comment, or (inside a flow collection) , ] or }.
Pos plainEnd(const std::string& t, Pos begin, bool inFlow)
{
    Pos i = begin;
    while (i < t.size() && t[i] != '\n' && !(t[i] == '#' && i > begin && space(t[i - 1])) &&
           !(inFlow && (t[i] == ',' || t[i] == ']' || t[i] == '}')))
        ++i;
    while (i > begin && space(t[i - 1])) --i;
    return i;
}

// The end of a block collection that is the value of a key at column `keyColumn`: the start of
// the first later line, not blank or a comment, indented no deeper than the key (its newline kept).
Pos blockEnd(const std::string& t, Pos from, int keyColumn)
{
    Pos line = t.find('\n', from);
    while (line != std::string::npos) {
        const Pos start = line + 1;
        Pos first = start;
        while (first < t.size() && space(t[first])) ++first;
        const bool empty = first >= t.size() || t[first] == '\n' || t[first] == '#';
        if (!empty && static_cast<int>(first - start) <= keyColumn) return line;
        line = t.find('\n', start);
    }
    Pos end = t.size();
    while (end > from && (t[end - 1] == '\n' || space(t[end - 1]))) --end;
    return end;
}

std::string flowText(const YAML::Node& value)
{
    YAML::Emitter out;
    out.SetMapFormat(YAML::Flow);
    out.SetSeqFormat(YAML::Flow);
    out << value;
    return out.c_str();
}

// "k1: {k2: value}" for the keys below an existing mapping.
std::string nestedText(const std::vector<std::string>& keys, std::size_t from, const std::string& value)
{
    std::string text = value;
    for (std::size_t i = keys.size(); i-- > from + 1;) text = "{" + keys[i] + ": " + text + "}";
    return keys[from] + ": " + text;
}

class Patcher {
public:
    Patcher(std::string text, std::string path) : text_(std::move(text)), path_(std::move(path)) {}

    bool apply(const std::string& edit)
    {
        const Pos eq = edit.find('=');
        std::vector<std::string> keys = split(edit.substr(0, eq), '.');
        const std::string value = flowText(readYaml(edit.substr(eq + 1), path_));
        const YAML::Node root = YAML::Load(text_);
        const YAML::Node nodes = root["nodes"];
        const bool outputBlock = keys.front() == "output" && !(nodes && nodes.IsMap() && nodes["output"] && nodes["output"].IsMap());
        if (!outputBlock) keys.insert(keys.begin(), "nodes");
        return place(root, keys, value);
    }

    const std::string& text() const { return text_; }

private:
    bool place(YAML::Node map, const std::vector<std::string>& keys, const std::string& value)
    {
        for (std::size_t i = 0; i < keys.size(); ++i) {
            if (!map.IsMap()) return false;
            std::optional<std::pair<YAML::Node, YAML::Node>> entry;
            for (auto it = map.begin(); it != map.end(); ++it)
                if (it->first.IsScalar() && it->first.Scalar() == keys[i]) entry = {it->first, it->second};
            if (!entry) return insert(map, nestedText(keys, i, value));
            if (i + 1 == keys.size()) return replace(map, entry->first, entry->second, value);
            map = entry->second;
        }
        return false;
    }

    bool replace(const YAML::Node& parent, const YAML::Node& key, const YAML::Node& node, const std::string& value)
    {
        const Pos at = static_cast<Pos>(node.Mark().pos);
        if (node.Mark().is_null() || at >= text_.size() || node.IsNull()) return false;
        const char c = text_[at];
        if (c == '&' || c == '*' || c == '!' || c == '|' || c == '>') return false;  // anchors, aliases, tags, block scalars
        if (node.IsScalar() || node.Style() == YAML::EmitterStyle::Flow) {
            std::optional<Pos> end;
            if (c == '"' || c == '\'') end = quotedEnd(text_, at);
            else if (c == '[' || c == '{') end = flowEnd(text_, at);
            else if (node.IsScalar()) end = plainEnd(text_, at, parent.Style() == YAML::EmitterStyle::Flow);
            if (!end) return false;
            text_.replace(at, *end - at, value);
            return true;
        }
        // A block collection: from after the key's colon to the end of its block.
        const Pos keyAt = static_cast<Pos>(key.Mark().pos);
        const Pos colon = text_.find(':', keyAt);
        if (colon == std::string::npos || colon > at) return false;
        const Pos end = blockEnd(text_, colon, key.Mark().column);
        text_.replace(colon + 1, end - colon - 1, " " + value);
        return true;
    }

    bool insert(const YAML::Node& map, const std::string& entry)
    {
        const Pos at = static_cast<Pos>(map.Mark().pos);
        if (map.Mark().is_null() || at > text_.size()) return false;
        if (map.Style() == YAML::EmitterStyle::Flow) {
            if (at >= text_.size() || text_[at] != '{') return false;
            const auto end = flowEnd(text_, at);
            if (!end) return false;
            Pos close = *end - 1;
            while (close > at + 1 && space(text_[close - 1])) --close;
            text_.insert(close, (map.size() > 0 ? ", " : "") + entry);
            return true;
        }
        if (map.size() == 0) return false;
        // Before the mapping's first key, at its indentation.
        const YAML::Node first = map.begin()->first;
        const Pos firstAt = static_cast<Pos>(first.Mark().pos);
        if (first.Mark().is_null() || firstAt >= text_.size()) return false;
        const Pos start = lineStart(text_, firstAt);
        if (text_.find_first_not_of(" \t", start) != firstAt) return false;  // "- key: ..." and the like
        text_.insert(start, std::string(static_cast<Pos>(first.Mark().column), ' ') + entry + "\n");
        return true;
    }

    std::string text_, path_;
};

}  // namespace

std::optional<std::string> patchSceneText(const std::string& text, const std::string& path,
                                          const std::vector<std::string>& edits)
{
    Patcher patcher(text, path);
    for (const auto& edit : edits)
        if (edit.find('=') == std::string::npos || !patcher.apply(edit)) return std::nullopt;
    return patcher.text();
}

}  // namespace mgr
