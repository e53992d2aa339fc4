#include "runtime/render/output.h"

#include "runtime/engine/graph.h"
#include "runtime/base/text.h"
#include "runtime/render/frame.h"

namespace mgr {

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
    const Json camera = out.value("camera", Json::object());
    r.camera.azimuth = camera.value("azimuth", 0.0);
    r.camera.elevation = camera.value("elevation", 0.0);
    r.camera.fov = camera.value("fov", 30.0);
    if (camera.contains("distance")) r.camera.distance = camera["distance"].get<double>();
    if (camera.contains("target"))
        r.camera.target = glm::dvec3(camera["target"][0].get<double>(), camera["target"][1].get<double>(),
                                     camera["target"][2].get<double>());
    if (camera.value("projection", std::string("perspective")) == "orthographic") r.camera.projection = Projection::Orthographic;
    return r;
}

}  // namespace mgr
