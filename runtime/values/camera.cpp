// The camera value type: made by the camera.* nodes, read by shader.photo; small, in memory only.
#include <sstream>

#include "runtime/engine/value_type.h"
#include "runtime/model/camera.h"
#include "runtime/model/volume.h"

namespace mgr {

std::string PhotoCamera::describe() const
{
    std::ostringstream out;
    if (kind == CameraKind::Planar) {
        out << "planar camera at (" << vec3Text(centre, ", ") << ") mm looking (" << vec3Text(forward, ", ") << "), photo "
            << photoSize.x << " x " << photoSize.y << " px";
    } else {
        out << "cylinder map: axis (" << vec3Text(cylinder.axis, ", ") << ") through (" << vec3Text(cylinder.origin, ", ")
            << ") mm, reference (" << vec3Text(cylinder.reference, ", ") << "), kappa " << cylinder.kappa << " /mm, phi " << cylinder.phi;
    }
    return out.str();
}

// Where the point falls on the photo: how a scene's camera is aligned by hand.
std::string PhotoCamera::probe(double x, double y, double z) const
{
    const glm::dvec3 at(x, y, z);
    const glm::dvec2 pq = project(at);
    std::ostringstream out;
    out << "p: " << pq.x << "\nq: " << pq.y << "\nsees: " << (sees(at) ? "yes" : "no") << "\nfacing: " << vec3Text(facing(at), ", ") << "\n";
    if (kind == CameraKind::Planar) out << "pixel: " << pq.x * photoSize.x - 0.5 << ", " << pq.y * photoSize.y - 0.5 << "\n";
    return out.str();
}

namespace {
const ValueTypeRegistration cameraType{ValueTypeDef{
    .type = PhotoCamera::kType,
    .doc = "a photo's camera: world mm to photo coordinates (planar pinhole or the seed's cylinder map)",
    .madeOn = MadeOn::AnyThread,
    .codec = std::nullopt,
    .exporter = std::nullopt,
    .gpu = std::nullopt,
}};
}  // namespace

}  // namespace mgr
