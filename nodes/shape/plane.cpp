// shape.plane: a world plane from a point and a normal, or a patient plane at a position, or
// placed from a medial model's coordinates (at a u, or where the model comes closest to a mesh).
#include <cmath>
#include <limits>

#include "runtime/base/text.h"
#include "runtime/engine/node_context.h"
#include "runtime/model/medial.h"
#include "runtime/model/mesh.h"
#include "runtime/model/plane.h"

namespace mgr {
namespace {

constexpr int kAround = 32;  // medial points sampled around the object at one u
constexpr int kNearGrid = 96;  // boundary samples along u and around v, for `closest_to`
constexpr double kMostTurn = 45.0;  // degrees `closest_to` may turn the mode's plane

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

// Where a model's boundary (t = 1) comes closest to a mesh: the model's u there, its point and
// the mesh's vertex (brute force over the boundary sampled kNearGrid x kNearGrid in (u, v)).
struct Closest {
    double u = 0.5;
    glm::dvec3 onModel{0.0}, onMesh{0.0};
};

Closest closestTo(const MedialModel& m, const Mesh& mesh)
{
    Closest best;
    double nearest = std::numeric_limits<double>::infinity();  // squared, mm^2
    for (int i = 0; i < kNearGrid; ++i) {
        const float u = static_cast<float>(i) / (kNearGrid - 1);
        for (int k = 0; k < kNearGrid; ++k) {
            const glm::dvec3 b(m.boundary(u, (k + 0.5f) / kNearGrid));
            for (const glm::vec3& x : mesh.positions) {
                const glm::dvec3 d = glm::dvec3(x) - b;
                const double square = glm::dot(d, d);
                if (square < nearest) nearest = square, best = {u, b, glm::dvec3(x)};
            }
        }
    }
    return best;
}

// Along a slab's sheet: its medial points at u spread across it; the widest spread, square to
// the curve, lies in the sheet; the normal is square to both.
glm::dvec3 sheetNormal(const NodeContext& c, const MedialModel& m, const std::vector<glm::dvec3>& ring, const glm::dvec3& centre,
                       const glm::dvec3& tangent)
{
    glm::dvec3 across(0.0);
    for (const auto& q : ring) {
        glm::dvec3 d = q - centre;
        d -= glm::dot(d, glm::normalize(tangent)) * glm::normalize(tangent);
        if (glm::length(d) > glm::length(across)) across = d;
    }
    if (m.kind == MedialKind::Tube || glm::length(across) < 1e-3)
        throw c.error("mode", "'" + c.text("model") + "' is a tube: it has a medial curve, not a sheet to be tangent to (use mode: across)");
    return glm::normalize(glm::cross(tangent, across));
}

// Turns the plane about the least angle so that it holds the line between the two closest
// points, and moves it through their middle: a slice that shows both objects where they meet.
void holdBoth(const NodeContext& c, const Closest& closest, Plane& p)
{
    p.point = 0.5 * (closest.onModel + closest.onMesh);
    const glm::dvec3 gap = closest.onMesh - closest.onModel;
    if (glm::length(gap) < 1e-6) return;  // touching: the plane through the contact
    const glm::dvec3 line = glm::normalize(gap);
    const double turn = 90.0 - glm::degrees(std::acos(std::min(1.0, std::abs(glm::dot(p.normal, line)))));
    if (turn > kMostTurn)  // the neighbour lies off the model along the normal: not the mode's plane any more
        throw c.error("closest_to", "'" + c.text("closest_to") + "' lies off '" + c.text("model") + "' along the plane's normal (mode: " +
                                        c.text("mode") + "): the plane would turn " + formatNumber(std::round(turn)) +
                                        " degrees to hold both closest points; use the other mode");
    p.normal = glm::normalize(p.normal - glm::dot(p.normal, line) * line);
}

// The plane square to the medial curve at u, or tangent to a slab's medial sheet there; with
// `closest_to`, at the u where the model comes closest to the mesh, turned to hold both
// closest points and through their middle.
void placeFromModel(const NodeContext& c, Plane& p)
{
    const auto& m = c.inputAs<MedialModel>("model");
    if (m.rows.size() < 2) throw c.error("model", "'" + c.text("model") + "' has fewer than two rows of atoms");
    std::optional<Closest> closest;
    if (c.has("closest_to")) {
        const auto& mesh = c.inputAs<Mesh>("closest_to");
        if (mesh.positions.empty()) throw c.error("closest_to", "'" + c.text("closest_to") + "' has no vertices");
        closest = closestTo(m, mesh);
    }
    const double u = closest ? closest->u : c.number("u"), h = 0.01;
    const std::vector<glm::dvec3> ring = medialRing(m, u);
    p.point = mean(ring);
    const glm::dvec3 tangent = mean(medialRing(m, std::min(1.0, u + h))) - mean(medialRing(m, std::max(0.0, u - h)));
    if (!(glm::length(tangent) > 1e-9)) throw c.error("u", "the medial curve of '" + c.text("model") + "' has no direction at u = " + formatNumber(u));
    if (c.text("mode") == "across") {
        p.normal = glm::normalize(tangent);
    } else {
        p.normal = sheetNormal(c, m, ring, p.point, tangent);
    }
    if (closest) holdBoth(c, *closest, p);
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
    if (c.has("closest_to") && !c.has("model")) throw c.error("closest_to", "'closest_to' places the plane from a 'model': give one");
    if (c.has("closest_to") && c.has("u")) throw c.error("u", "give 'u' or 'closest_to', not both: 'closest_to' chooses the u");
    if (!c.has("model")) planeOf(c);  // a model's plane needs the model: at evaluation
}

Outputs evaluate(NodeContext& c) { return {{"plane", planeOf(c)}}; }

const NodeRegistration registration{NodeTypeDef{
    .name = "shape.plane",
    .doc = "A world plane (point and normal, axial/coronal/sagittal at a position, or from a medial model's coordinates): for clipping, cut planes and slices.",
    .inputs = {{"model", {MedialModel::kType}, Arity::Optional}, {"closest_to", {Mesh::kType}, Arity::Optional}},
    .outputs = {{"plane", Plane::kType, "the plane, world mm, unit normal"}},
    .fileParams = {},
    .cache = CachePolicy::Memory,
    .check = check,
    .evaluate = evaluate,
}};

}  // namespace
}  // namespace mgr
