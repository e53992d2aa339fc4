// shape.plane: a world plane from a point and a normal, or a patient plane at a position.
#include "runtime/engine/node_context.h"
#include "runtime/model/medial.h"
#include "runtime/base/text.h"
#include "runtime/model/plane.h"

namespace mgr {
namespace {

constexpr int kAround = 32;  // medial points sampled around the object at one u

// The medial points at u, around the object.
std::vector<glm::dvec3> medialRing(const MedialModel& m, double u)
{
    std::vector<glm::dvec3> ring;
    for (int k = 0; k < kAround; ++k) ring.push_back(glm::dvec3(m.medial(static_cast<float>(u), (k + 0.5f) / kAround)));
    return ring;
}

glm::dvec3 mean(const std::vector<glm::dvec3>& points)
{
    glm::dvec3 sum(0.0);
    for (const auto& p : points) sum += p;
    return sum / static_cast<double>(points.size());
}

// The plane square to the medial curve at u, or tangent to a slab's medial sheet there.
void placeFromModel(const NodeContext& c, Plane& p)
{
    const auto& m = c.inputAs<MedialModel>("model");
    if (m.rows.size() < 2) throw c.error("model", "'" + c.text("model") + "' has fewer than two rows of atoms");
    const double u = c.number("u"), h = 0.01;
    const std::vector<glm::dvec3> ring = medialRing(m, u);
    p.point = mean(ring);
    const glm::dvec3 tangent = mean(medialRing(m, std::min(1.0, u + h))) - mean(medialRing(m, std::max(0.0, u - h)));
    if (!(glm::length(tangent) > 1e-9)) throw c.error("u", "the medial curve of '" + c.text("model") + "' has no direction at u = " + formatNumber(u));
    if (c.text("mode") == "across") {
        p.normal = glm::normalize(tangent);
        return;
    }
    // Along a slab's sheet: its medial points at u spread across it; the widest spread, square
    // to the curve, lies in the sheet.
    glm::dvec3 across(0.0);
    for (const auto& q : ring) {
        glm::dvec3 d = q - p.point;
        d -= glm::dot(d, glm::normalize(tangent)) * glm::normalize(tangent);
        if (glm::length(d) > glm::length(across)) across = d;
    }
    if (m.kind == MedialKind::Tube || glm::length(across) < 1e-3)
        throw c.error("mode", "'" + c.text("model") + "' is a tube: it has a medial curve, not a sheet to be tangent to (use mode: across)");
    p.normal = glm::normalize(glm::cross(tangent, across));
}

std::shared_ptr<Plane> planeOf(const NodeContext& c)
{
    auto p = std::make_shared<Plane>();
    if (c.has("model")) {
        placeFromModel(c, *p);
    } else if (c.has("orientation")) {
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

void check(NodeContext& c)
{
    if (!c.has("model")) planeOf(c);  // a model's plane needs the model: at evaluation
}

Outputs evaluate(NodeContext& c) { return {{"plane", planeOf(c)}}; }

const NodeRegistration registration{NodeTypeDef{
    .name = "shape.plane",
    .doc = "A world plane (point and normal, or axial/coronal/sagittal at a position): for clipping and cut planes.",
    .inputs = {{"model", {MedialModel::kType}, Arity::Optional}},
    .outputs = {{"plane", Plane::kType, "the plane, world mm, unit normal"}},
    .fileParams = {},
    .cache = CachePolicy::Memory,
    .check = check,
    .evaluate = evaluate,
}};

}  // namespace
}  // namespace mgr
