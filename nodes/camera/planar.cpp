// camera.planar: a calibrated pinhole camera for photo mapping (the seed's planar images,
// L3658-3727): intrinsics and a pose, or the 3 x 4 projection matrix a calibration toolbox gives.
#include "runtime/engine/node_context.h"
#include "runtime/model/camera.h"

namespace mgr {
namespace {

glm::dvec2 vec2(const Json& v) { return {v.at(0).get<double>(), v.at(1).get<double>()}; }

ProjectionRows rowsOf(const Json& matrix)
{
    ProjectionRows rows;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) rows[r][c] = matrix.at(r).at(c).get<double>();
    return rows;
}

std::shared_ptr<PhotoCamera> cameraOf(const NodeContext& c)
{
    const Json& size = c.param("size");
    const glm::ivec2 photo(size.at(0).get<int>(), size.at(1).get<int>());
    try {
        if (c.has("matrix")) return std::make_shared<PhotoCamera>(planarCamera(rowsOf(c.param("matrix")), photo));
        Intrinsics k;
        k.focal = vec2(c.param("focal"));
        // The principal point defaults to the photo's middle (pixel centres at integers).
        k.centre = c.has("centre") ? vec2(c.param("centre")) : (glm::dvec2(photo) - 1.0) / 2.0;
        k.skew = c.number("skew");
        k.size = photo;
        return std::make_shared<PhotoCamera>(planarCamera(k, Pose{c.vec3("position"), c.vec3("look_at"), c.vec3("up")}));
    } catch (const CameraError& e) {
        throw c.error(e.field, e.message);
    }
}

void check(NodeContext& c) { cameraOf(c); }

Outputs evaluate(NodeContext& c) { return {{"camera", cameraOf(c)}}; }

const NodeRegistration registration{NodeTypeDef{
    .name = "camera.planar",
    .doc = "A calibrated pinhole camera (intrinsics and pose, or P = K[R|t]): where world points fall on its photo.",
    .inputs = {},
    .outputs = {{"camera", PhotoCamera::kType, "world mm to normalised photo coordinates (p, q), q down from the top row"}},
    .fileParams = {},
    .cache = CachePolicy::Memory,
    .dryRun = DryRun::Evaluate,  // no data: shader.photo bakes it into GLSL at `mgr validate`
    .check = check,
    .evaluate = evaluate,
}};

}  // namespace
}  // namespace mgr
