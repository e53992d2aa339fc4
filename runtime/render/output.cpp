#include "runtime/render/output.h"

#include <algorithm>

#include "runtime/engine/graph.h"
#include "runtime/base/text.h"
#include "runtime/render/frame.h"

namespace mgr {

namespace {

glm::dvec3 vec3Of(const Json& v) { return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()}; }

std::vector<std::string> keysOf(const Json& object)
{
    std::vector<std::string> names;
    if (object.is_object())
        for (auto it = object.begin(); it != object.end(); ++it) names.push_back(it.key());
    return names;
}

// The names of output.FIELD in the file's order (JSON objects here keep no order).
std::vector<std::string> namesInFile(const Scene& scene, const std::string& field)
{
    YAML::Node block;
    std::vector<std::string> names;
    if (findYaml(scene.root, {"output", field}, block) && block.IsMap())
        for (const auto& item : block) names.push_back(item.first.Scalar());
    return names;
}

class CameraReader {
public:
    explicit CameraReader(const Scene& scene) : scene_(scene) {}

    // The camera at output.<at...>: an object, or a name in output.cameras.
    Camera read(const std::vector<std::string>& at) const
    {
        const Json* j = jsonAt(scene_.output(), at);
        if (j->is_string()) return named(j->get<std::string>(), at);
        return fromObject(*j, at);
    }

private:
    const Scene& scene_;

    SceneError error(const std::vector<std::string>& at, const std::string& message) const
    {
        return SceneError(scene_.outputMark(at), "", "output." + join(at, "."), message);
    }

    Camera named(const std::string& name, const std::vector<std::string>& at) const
    {
        const Json* cameras = jsonAt(scene_.output(), {"cameras"});
        if (!cameras || !cameras->contains(name)) {
            const auto names = cameras ? keysOf(*cameras) : std::vector<std::string>{};
            throw error(at, "no camera '" + name + "' in output.cameras" +
                                (names.empty() ? std::string(" (the scene names none)") : didYouMean(name, names)));
        }
        return fromObject((*cameras)[name], {"cameras", name});
    }

    Camera fromObject(const Json& j, const std::vector<std::string>& at) const
    {
        Camera c;
        c.fov = j.value("fov", 30.0);
        if (j.value("projection", std::string("perspective")) == "orthographic") c.projection = Projection::Orthographic;
        const bool posed = j.contains("position") || j.contains("look_at") || j.contains("direction") || j.contains("up");
        if (!posed) {
            c.azimuth = j.value("azimuth", 0.0);
            c.elevation = j.value("elevation", 0.0);
            if (j.contains("distance")) c.distance = j["distance"].get<double>();
            if (j.contains("target")) c.target = vec3Of(j["target"]);
            return c;
        }
        for (const char* orbit : {"azimuth", "elevation", "distance", "target"})
            if (j.contains(orbit))
                throw error(at, std::string("'") + orbit + "' is an orbit camera's, 'position' a posed one's: give one kind");
        if (!j.contains("position")) throw error(at, "a posed camera needs 'position' (the eye, mm)");
        if (j.contains("look_at") == j.contains("direction"))
            throw error(at, "a posed camera needs one of 'look_at' (a point) or 'direction'");
        const glm::dvec3 eye = vec3Of(j["position"]);
        const glm::dvec3 direction = j.contains("look_at") ? vec3Of(j["look_at"]) - eye : vec3Of(j["direction"]);
        const glm::dvec3 up = j.contains("up") ? vec3Of(j["up"]) : glm::dvec3(0, 0, 1);
        c.pose = makePose(eye, direction, up);
        if (!c.pose)
            throw error(at, glm::length(direction) > 0 ? "'up' lies along the view: it must not"
                                                       : "the view has no direction: 'look_at' is the position");
        return c;
    }

public:
    CameraPath path(const std::string& name) const
    {
        const Json& j = scene_.output()["paths"][name];
        CameraPath p;
        p.frames = j.value("frames", 60);
        const Json& keys = j["keys"];
        const size_t withAt = std::count_if(keys.begin(), keys.end(), [](const Json& k) { return k.contains("at"); });
        if (withAt != 0 && withAt != keys.size())
            throw error({"paths", name, "keys"}, "give 'at' on every key or on none");
        for (size_t k = 0; k < keys.size(); ++k) {
            const std::vector<std::string> at{"paths", name, "keys", std::to_string(k)};
            CameraKey key;
            key.at = withAt ? keys[k]["at"].get<double>() : static_cast<double>(k) / (keys.size() - 1);
            if (k > 0 && !(key.at > p.keys.back().at))
                throw error(at, "'at' must increase from key to key (" + formatNumber(p.keys.back().at) + " before it)");
            std::vector<std::string> cameraAt = at;
            cameraAt.push_back("camera");
            key.camera = read(cameraAt);
            if (keys[k].contains("time")) key.time = keys[k]["time"].get<double>();
            p.keys.push_back(key);
        }
        return p;
    }
};

}  // namespace

// The compositor to show: --view, else output.view, else the last node whose output is a frame.
std::string outputView(const Scene& scene, const std::string& requested)
{
    const Json& output = scene.output();
    std::string view = requested.empty() ? output.value("view", std::string()) : requested;
    if (view.empty())
        for (const auto& node : scene.nodes) {
            const NodePorts ports = portsOf(node, scene);
            if (!ports.outputs.empty() && ports.outputs.front().type == FrameSource::kType) view = node.id;
        }
    if (view.empty()) throw SceneError({scene.path, 0, 0}, "", "", "the scene has no compositor to render");
    const auto [id, port] = splitReference(view);
    const NodeSpec* node = scene.find(id);
    if (!node) throw SceneError({scene.path, 0, 0}, id, "", "no such node" + didYouMean(id, scene.ids()));
    const NodePorts ports = portsOf(*node, scene);  // `out` points into it
    const OutputDecl* out = ports.output(port);
    if (!out || out->type != FrameSource::kType)
        throw SceneError(node->mark, id, "", "is not a compositor: it does not output a frame");
    return view;
}

std::vector<std::string> cameraNames(const Scene& scene) { return namesInFile(scene, "cameras"); }
std::vector<std::string> pathNames(const Scene& scene) { return namesInFile(scene, "paths"); }

std::optional<Camera> namedCamera(const Scene& scene, const std::string& name)
{
    const Json* cameras = jsonAt(scene.output(), {"cameras"});
    if (!cameras || !cameras->contains(name)) return std::nullopt;
    return CameraReader(scene).read({"cameras", name});
}

std::optional<CameraPath> namedPath(const Scene& scene, const std::string& name)
{
    const Json* paths = jsonAt(scene.output(), {"paths"});
    if (!paths || !paths->contains(name)) return std::nullopt;
    return CameraReader(scene).path(name);
}

// The scene's `output` block; what it leaves out keeps FrameRequest's defaults, which are
// scene.schema.json's (tests/golden_test.cpp checks that they agree).
FrameRequest outputRequest(const Scene& scene)
{
    FrameRequest r;
    const Json& out = scene.output();
    if (out.contains("size")) r.size = {out["size"][0].get<int>(), out["size"][1].get<int>()};
    if (out.contains("background")) {
        const Json& b = out["background"];
        r.background = {b[0].get<float>(), b[1].get<float>(), b[2].get<float>(), b.size() > 3 ? b[3].get<float>() : 1.0f};
    }
    const CameraReader reader(scene);
    if (out.contains("camera")) r.camera = reader.read({"camera"});
    for (const auto& name : cameraNames(scene)) reader.read({"cameras", name});
    for (const auto& name : pathNames(scene)) reader.path(name);
    return r;
}

}  // namespace mgr
