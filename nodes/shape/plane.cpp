// shape.plane: a world plane from a point and a normal, or a patient plane at a position.
#include "runtime/engine/node_context.h"
#include "runtime/model/plane.h"

namespace mgr {
namespace {

std::shared_ptr<Plane> planeOf(const NodeContext& c)
{
    auto p = std::make_shared<Plane>();
    if (c.has("orientation")) {
        const std::string o = c.text("orientation");
        const int axis = o == "sagittal" ? 0 : o == "coronal" ? 1 : 2;
        p->normal = glm::dvec3(0.0);
        p->normal[axis] = 1.0;
        p->point = glm::dvec3(0.0);
        p->point[axis] = c.number("position");
    } else {
        p->point = c.vec3("point");
        const glm::dvec3 n = c.vec3("normal");
        const double length = glm::length(n);
        if (!(length > 1e-9) || !std::isfinite(length)) throw c.error("normal", "a plane's normal must not be zero");
        p->normal = n / length;
    }
    if (c.flag("flip")) p->normal = -p->normal;
    return p;
}

void check(NodeContext& c) { planeOf(c); }

Outputs evaluate(NodeContext& c) { return {{"plane", planeOf(c)}}; }

const NodeRegistration registration{NodeTypeDef{
    .name = "shape.plane",
    .doc = "A world plane (point and normal, or axial/coronal/sagittal at a position): for clipping and cut planes.",
    .inputs = {},
    .outputs = {{"plane", Plane::kType, "the plane, world mm, unit normal"}},
    .fileParams = {},
    .cache = CachePolicy::Memory,
    .check = check,
    .evaluate = evaluate,
}};

}  // namespace
}  // namespace mgr
