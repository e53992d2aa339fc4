// camera.cylinder: the seed's cylindrical photo map (Eqn 7, Program 12, L3541-3656): a photo
// wrapped around an axis, p from the angle about it, q from the height along it.
#include "runtime/engine/node_context.h"
#include "runtime/model/camera.h"

namespace mgr {
namespace {

std::shared_ptr<PhotoCamera> cameraOf(const NodeContext& c)
{
    CylinderMap map;
    map.origin = c.vec3("origin");
    map.axis = c.vec3("axis");
    map.reference = c.vec3("reference");
    map.kappa = c.number("kappa");
    map.phi = c.number("phi");
    try {
        return std::make_shared<PhotoCamera>(cylinderCamera(map));
    } catch (const CameraError& e) {
        throw c.error(e.field, e.message);
    }
}

void check(NodeContext& c) { cameraOf(c); }

Outputs evaluate(NodeContext& c) { return {{"camera", cameraOf(c)}}; }

const NodeRegistration registration{NodeTypeDef{
    .name = "camera.cylinder",
    .doc = "The seed's cylindrical photo map (Eqn 7): p = fract(theta / 2 pi + phi) about an axis, q = 0.5 - kappa h along it.",
    .inputs = {},
    .outputs = {{"camera", PhotoCamera::kType, "world mm to photo coordinates (p, q), q down from the top row"}},
    .fileParams = {},
    .cache = CachePolicy::Memory,
    .dryRun = DryRun::Evaluate,  // no data: shader.photo bakes it into GLSL at `mgr validate`
    .check = check,
    .evaluate = evaluate,
}};

}  // namespace
}  // namespace mgr
