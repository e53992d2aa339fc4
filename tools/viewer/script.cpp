#include "runtime/base/paths.h"
#include "tools/viewer/script.h"

#include <set>

#include "runtime/engine/scene_error.h"

namespace mgr::viewer {

namespace fs = std::filesystem;

namespace {

const std::set<std::string> kKinds{"frames", "idle", "set", "write", "replace", "camera", "drag", "screenshot", "capture", "save", "expect", "quit"};

void require(bool ok, const SourceMark& mark, const std::string& message)
{
    if (!ok) throw SceneError(mark, "", "", message);
}

void checkArgs(const Action& a, const SourceMark& mark)
{
    const Json& v = a.args;
    if (a.kind == "frames") require(v.is_number_integer() && v.get<int>() >= 0, mark, "frames: expected a count");
    if (a.kind == "screenshot" || a.kind == "save" || a.kind == "capture") require(v.is_string(), mark, a.kind + ": expected a file name");
    if (a.kind == "set" || a.kind == "camera" || a.kind == "expect") require(v.is_object(), mark, a.kind + ": expected a mapping");
    if (a.kind == "write" || a.kind == "replace")
        require(v.is_object() && v.contains("file") && v["file"].is_string() &&
                    ((v.contains("text") && v["text"].is_string()) || (v.contains("from") && v["from"].is_string())),
                mark, a.kind + ": expected {file: NAME, text: TEXT} or {file: NAME, from: OTHER}");
    if (a.kind == "drag") require(v.is_object() && v.value("frames", 0) > 0, mark, "drag: expected {frames: N, azimuth: DEGREES}");
}

}  // namespace

std::vector<Action> loadScript(const fs::path& file)
{
    std::string text;
    try {
        text = readFile(file);
    } catch (const IoError& e) {
        throw SceneError({file.string(), 0, 0}, "", "", std::string("cannot open script: ") + e.what());
    }
    const YAML::Node root = readYaml(text, file.string());
    require(root.IsSequence(), toSourceMark(root.Mark(), file.string()), "a script is a list of actions");
    std::vector<Action> actions;
    for (const auto& item : root) {
        const SourceMark mark = toSourceMark(item.Mark(), file.string());
        require(item.IsMap(), mark, "an action is a mapping, e.g. {screenshot: out.png}");
        Action a;
        a.line = mark.line;
        for (const auto& kv : item) {
            const std::string key = kv.first.Scalar();
            if (key == "after") {
                a.after = kv.second.as<double>(0.0);
                require(a.after >= 0, mark, "after: expected seconds >= 0");
                continue;
            }
            require(kKinds.count(key), mark, "unknown action '" + key + "'");
            require(a.kind.empty(), mark, "one action per list item ('" + a.kind + "' and '" + key + "')");
            a.kind = key;
            a.args = yamlToJson(kv.second, file.string());
        }
        require(!a.kind.empty(), mark, "no action (only 'after')");
        checkArgs(a, mark);
        actions.push_back(std::move(a));
    }
    return actions;
}

}  // namespace mgr::viewer
