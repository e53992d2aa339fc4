// shader.plane: a cut plane, the plane's polygon inside a volume's box, coloured by ray-sample
// fragments per pixel; a layer for compositors like shader.surface's.
#include <algorithm>
#include <cmath>

#include "nodes/compositor/compositor.h"
#include "nodes/compositor/surfaces.h"
#include "runtime/engine/node_context.h"
#include "runtime/model/plane.h"
#include "runtime/model/volume.h"

namespace mgr {
namespace {

constexpr const char* kTemplate = "cutplane";

// The polygon where the plane crosses the box of voxel centres, as a triangle fan; empty when
// it misses the box.
Mesh polygonInBox(const Plane& plane, const Geometry& g)
{
    const glm::dmat4 toWorld = indexToWorld(g);
    const glm::dvec3 last = glm::dvec3(g.size) - 1.0;
    std::vector<glm::dvec3> corners;
    for (int k = 0; k < 8; ++k)
        corners.push_back(glm::dvec3(toWorld * glm::dvec4((k & 1) * last.x, ((k >> 1) & 1) * last.y, ((k >> 2) & 1) * last.z, 1.0)));
    std::vector<glm::dvec3> points;
    for (int a = 0; a < 8; ++a)
        for (int bit = 0; bit < 3; ++bit) {
            const int b = a | (1 << bit);
            if (b == a) continue;  // each edge once: from the corner with the bit clear
            const double da = plane.distance(corners[a]), db = plane.distance(corners[b]);
            if ((da < 0) == (db < 0) && da != 0) continue;
            const double t = da == db ? 0.0 : da / (da - db);
            points.push_back(glm::mix(corners[a], corners[b], t));
        }
    Mesh m;
    if (points.size() < 3) return m;
    glm::dvec3 centre(0.0);
    for (const auto& p : points) centre += p / static_cast<double>(points.size());
    // Around the normal, by angle in the plane.
    const glm::dvec3 u = glm::normalize(glm::abs(plane.normal.x) < 0.9 ? glm::cross(plane.normal, {1, 0, 0}) : glm::cross(plane.normal, {0, 1, 0}));
    const glm::dvec3 v = glm::cross(plane.normal, u);
    std::sort(points.begin(), points.end(), [&](const glm::dvec3& a, const glm::dvec3& b) {
        return std::atan2(glm::dot(a - centre, v), glm::dot(a - centre, u)) < std::atan2(glm::dot(b - centre, v), glm::dot(b - centre, u));
    });
    m.positions.push_back(glm::vec3(centre));
    for (const auto& p : points) m.positions.push_back(glm::vec3(p));
    const auto n = static_cast<std::uint32_t>(points.size());
    for (std::uint32_t i = 0; i < n; ++i) m.triangles.push_back({0, 1 + i, 1 + (i + 1) % n});
    m.normals.assign(m.positions.size(), glm::vec3(plane.normal));
    return m;
}

void check(NodeContext& c) { compositor::compileDry(c, kTemplate, "surface"); }

std::string glsl(NodeContext& c) { return compositor::glsl(c, kTemplate); }

Outputs evaluate(NodeContext& c)
{
    auto polygon = std::make_shared<Mesh>(polygonInBox(c.inputAs<Plane>("plane"), c.inputAs<Volume>("volume").geometry));
    if (polygon->triangles.empty())
        throw c.error("plane", "'" + c.text("plane") + "' does not cross the box of '" + c.text("volume") + "'");
    return {{"surface", makeLayer(c, kTemplate, polygon)}};
}

const NodeRegistration registration{NodeTypeDef{
    .name = "shader.plane",
    .doc = "A cut plane in the 3D view: a plane's polygon in a volume's box, coloured per pixel by ray-sample fragments.",
    .inputs = {{"plane", {Plane::kType}, Arity::One}, {"volume", {Volume::kType, Labels::kType}, Arity::One}},  // and the sinks
    .outputs = {{"surface", SurfaceLayer::kType, "the plane's polygon on the GPU with its program and opacity"}},
    .fileParams = {},
    .cache = CachePolicy::Memory,
    .check = check,
    .evaluate = evaluate,
    .ports = [](const NodeSpec& node, const Scene&) { return compositor::ports(node, kTemplate); },
    .schema = [](const NodeSpec& node, const Scene&) { return compositor::schema(node, kTemplate); },
    .implicitFiles = [](const NodeSpec&, const Scene&) { return compositor::shaderFiles({"cutplane.glsl", "surface.vert.glsl"}); },
    .glsl = glsl,
}};

}  // namespace
}  // namespace mgr
