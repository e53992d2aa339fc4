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

// The plane's polygon in the box as a triangle fan about its centre; empty when it misses.
Mesh polygonInBox(const Plane& plane, const Geometry& g)
{
    const std::vector<glm::dvec3> points = planeInBox(plane, g);
    Mesh m;
    if (points.size() < 3) return m;
    glm::dvec3 centre(0.0);
    for (const auto& p : points) centre += p / static_cast<double>(points.size());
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
