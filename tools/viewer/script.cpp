#include "runtime/base/paths.h"
#include "tools/viewer/script.h"

#include <set>

#include "runtime/base/text.h"
#include "runtime/engine/scene_error.h"
#include "tools/viewer/layouts.h"

namespace mgr::viewer {

namespace fs = std::filesystem;

namespace {

const std::set<std::string> kKinds{"frames", "idle", "set", "write", "replace", "camera", "drag", "slice_drag", "flashlight", "view", "layout", "path", "screenshot", "capture", "save", "expect", "stats", "quit"};

void require(bool ok, const SourceMark& mark, const std::string& message)
{
    if (!ok) throw SceneError(mark, "", "", message);
}

// Whether `v` has no `key`, or has it as a value `ok` accepts.
template <class Ok> bool optional(const Json& v, const char* key, Ok ok) { return !v.contains(key) || ok(v[key]); }
bool isNumber(const Json& x) { return x.is_number(); }
bool isCount(const Json& x) { return x.is_number_integer() && x.get<long long>() >= 0 && x.get<long long>() <= 1000000; }

void checkArgs(const Action& a, const SourceMark& mark)
{
    const Json& v = a.args;
    if (a.kind == "frames") require(isCount(v), mark, "frames: expected a count up to 1000000");
    if (a.kind == "screenshot" || a.kind == "save" || a.kind == "capture") require(v.is_string(), mark, a.kind + ": expected a file name");
    if (a.kind == "set" || a.kind == "expect") require(v.is_object(), mark, a.kind + ": expected a mapping");
    if (a.kind == "camera") require(v.is_object() || v.is_string(), mark, "camera: expected a mapping, or a name of output.cameras");
    if (a.kind == "path") require(v.is_string(), mark, "path: expected a name of output.paths");
    if (a.kind == "camera" && v.is_object())
        require(optional(v, "azimuth", isNumber) && optional(v, "elevation", isNumber) && optional(v, "distance", isNumber) &&
                    optional(v, "fov", isNumber), mark,
                "camera: azimuth, elevation and distance are numbers");
    if (a.kind == "expect")
        require(optional(v, "error", [](const Json& x) { return x.is_boolean(); }) &&
                    optional(v, "contains", [](const Json& x) { return x.is_string(); }),
                mark, "expect: {error: true|false, contains: TEXT}");
    if (a.kind == "write" || a.kind == "replace")
        require(v.is_object() && v.contains("file") && v["file"].is_string() &&
                    ((v.contains("text") && v["text"].is_string()) || (v.contains("from") && v["from"].is_string())),
                mark, a.kind + ": expected {file: NAME, text: TEXT} or {file: NAME, from: OTHER}");
    if (a.kind == "slice_drag")
        require(v.is_object() && v.contains("x") && isNumber(v["x"]) && v.contains("y") && isNumber(v["y"]) && v.contains("pixels") &&
                    isNumber(v["pixels"]),
                mark, "slice_drag: expected {x: FRACTION, y: FRACTION, pixels: UPWARD}");
    if (a.kind == "view")
        require(v.is_string(), mark, "view: expected one of A, P, L, R, S, I");
    if (a.kind == "layout") {
        const auto& names = layoutNames();
        require(v.is_string() && std::find(names.begin(), names.end(), v.get<std::string>()) != names.end(), mark,
                "layout: expected one of " + join(names, ", "));
    }
    if (a.kind == "flashlight")
        require(v.is_object() && !v.empty() && optional(v, "dx", isNumber) && optional(v, "dy", isNumber) && optional(v, "wheel", isNumber),
                mark, "flashlight: expected {dx: PIXELS, dy: PIXELS, wheel: STEPS}");
    if (a.kind == "drag")
        require(v.is_object() && v.contains("frames") && isCount(v["frames"]) && v["frames"].get<int>() > 0 &&
                    optional(v, "azimuth", isNumber),
                mark, "drag: expected {frames: N, azimuth: DEGREES}");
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
