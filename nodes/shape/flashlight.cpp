// shape.flashlight: the seed's importance flashlight, a sphere that culls toward the camera.
#include "runtime/engine/node_context.h"
#include "runtime/model/importance.h"

namespace mgr {
namespace {

Outputs evaluate(NodeContext& c)
{
    auto light = std::make_shared<Flashlight>();
    light->centre = c.vec3("center");
    light->radius = c.number("radius");
    light->edge = c.number("edge");
    light->importance = Importance{c.integer("rank"), c.text("interior") == "keep", c.number("zoom")};
    light->nodeId = c.id();
    return {{"flashlight", light}};
}

const NodeRegistration registration{NodeTypeDef{
    .name = "shape.flashlight",
    .doc = "A sphere that culls what lies between it and the camera: the seed's importance flashlight.",
    .inputs = {},
    .outputs = {{"flashlight", Flashlight::kType, "the sphere, its soft edge and its importance"}},
    .fileParams = {},
    .cache = CachePolicy::Memory,
    .check = {},
    .evaluate = evaluate,
}};

}  // namespace
}  // namespace mgr
