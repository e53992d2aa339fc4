// compositor.slice_view: a 2D slice view, every pixel one world point on a plane, coloured by
// ray-sample fragments.
#include <algorithm>

#include "nodes/compositor/clipping.h"
#include "nodes/compositor/compositor.h"
#include "runtime/engine/node_context.h"
#include "runtime/gl/debug.h"
#include "runtime/gl/pipeline.h"
#include "runtime/model/plane.h"
#include "runtime/render/frame.h"

namespace mgr {
namespace {

constexpr const char* kTemplate = "slice_view";

class SliceView : public FrameSource {
public:
    compositor::Drawn drawn;
    Plane plane;
    PlaneAxes axes;
    glm::dvec3 centre{0.0};
    glm::dvec2 extent{1.0};   // mm the plane's crossing with the box spans along right and up
    double field = 0;         // mm the shorter side spans; 0: fit the extent
    Clipping clipping;
    std::optional<SliceDrag> drag;  // the parameter that moves the plane, if one does
    mutable std::unique_ptr<gl::Framebuffer> target;

    std::string describe() const override { return "slice view, " + plane.describe(); }
    Bounds bounds() const override { return {centre, 0.5 * glm::length(extent)}; }
    Frame render(const FrameRequest& request) const override;
    std::optional<SliceDrag> sliceAt(glm::dvec2, glm::ivec2 size) const override
    {
        if (!drag) return std::nullopt;
        SliceDrag d = *drag;
        d.mmPerPixel = 2.0 * halfSize(size).y / size.y;
        return d;
    }
    std::optional<glm::dvec3> worldAt(glm::dvec2 pixel, glm::ivec2 size) const override
    {
        const glm::dvec2 half = halfSize(size);
        const double x = 2.0 * pixel.x / size.x - 1.0, y = 1.0 - 2.0 * pixel.y / size.y;  // NDC, y up
        return centre + x * half.x * axes.right + y * half.y * axes.up;
    }

    // mm per NDC unit along the frame's x and y: square pixels, the extent (or field) fitted.
    glm::dvec2 halfSize(glm::ivec2 size) const
    {
        const double aspect = static_cast<double>(size.x) / size.y;
        double halfH = field > 0 ? (aspect >= 1 ? field / 2 : field / 2 / aspect) : std::max(extent.y / 2, extent.x / 2 / aspect);
        return {halfH * aspect, halfH};
    }
};

Frame SliceView::render(const FrameRequest& request) const
{
    gl::ScopedNode scope(drawn.nodeId);
    if (!target || target->size() != request.size)
        target = std::make_unique<gl::Framebuffer>(gl::FramebufferDesc{request.size, GL_RGBA32F, true});
    const gl::Program& p = *drawn.program;
    const glm::dvec2 half = halfSize(request.size);
    p.set("u_origin", glm::vec3(centre));
    p.set("u_right", glm::vec3(axes.right * half.x));
    p.set("u_up", glm::vec3(axes.up * half.y));
    p.set("u_normal", glm::vec3(plane.normal));
    p.set("u_background", request.background);
    clipping.apply(p);
    drawn.bindFragments(0, request.time);
    gl::draw(drawn.gpu->gl(), {.target = target.get(), .program = &p, .pipeline = {.depth = gl::Depth::Always}});
    gl::checkErrors("rendering");
    return frameFrom(*target);
}

// The plane: the node's `plane`, else the patient plane through the volume's centre or at `location`.
Plane planeOf(const NodeContext& c, const Geometry& g)
{
    if (c.has("plane")) return c.inputAs<Plane>("plane");
    Plane p;
    const std::string o = c.text("orientation");
    const int axis = o == "sagittal" ? 0 : o == "coronal" ? 1 : 2;
    p.normal = glm::dvec3(0.0);
    p.normal[axis] = 1.0;
    p.point = boundsOf(g).center;
    if (c.has("location")) p.point[axis] = c.number("location");
    return p;
}

void checkParams(const NodeContext& c)
{
    checkClipping(c);
    if (c.has("plane") && (c.has("orientation") || c.has("location")))
        throw c.error("plane", "a slice view takes 'plane' or 'orientation' and 'location', not both");
}

void check(NodeContext& c)
{
    checkParams(c);
    compositor::compileDry(c, kTemplate, "fullscreen");
}

std::string glsl(NodeContext& c) { return compositor::glsl(c, kTemplate); }

// What moves the plane along its normal: the node's own `location`, or the `position` of the
// patient plane it takes; none for a plane from a point and normal or a model.
std::optional<SliceDrag> dragOf(const NodeContext& c, const Plane& plane)
{
    const int axis = std::abs(plane.normal.x) > 0.5 ? 0 : std::abs(plane.normal.y) > 0.5 ? 1 : 2;
    if (!c.has("plane")) return SliceDrag{c.id() + ".location", plane.point[axis], 1.0};
    const std::string source = splitReference(c.text("plane")).first;
    const NodeSpec* node = c.scene().find(source);
    if (!node || !node->params.contains("orientation")) return std::nullopt;
    const double position = node->params.contains("position") ? node->params["position"].get<double>() : 0.0;
    return SliceDrag{source + ".position", position, 1.0};
}

Outputs evaluate(NodeContext& c)
{
    checkParams(c);
    auto v = std::make_shared<SliceView>();
    v->drawn = compositor::draw(c, kTemplate, "fullscreen");
    v->plane = planeOf(c, v->drawn.frame);
    v->axes = viewAxes(v->plane);
    const std::vector<glm::dvec3> corners = planeInBox(v->plane, v->drawn.frame);
    if (corners.size() < 3)
        throw c.error(c.has("plane") ? "plane" : "location", "the slice does not cross the box of '" + c.text("volume") + "'");
    glm::dvec2 lo(1e300), hi(-1e300);
    for (const auto& p : corners) {
        const glm::dvec2 q(glm::dot(p - v->plane.point, v->axes.right), glm::dot(p - v->plane.point, v->axes.up));
        lo = glm::min(lo, q);
        hi = glm::max(hi, q);
    }
    v->extent = glm::max(hi - lo, glm::dvec2(1e-3));
    const glm::dvec2 mid = (lo + hi) / 2.0;
    v->centre = v->plane.point + mid.x * v->axes.right + mid.y * v->axes.up;
    v->field = c.has("field") ? c.number("field") : 0.0;
    v->clipping = clippingOf(c, false);
    v->drag = dragOf(c, v->plane);
    return {{"frame", v}};
}

const NodeRegistration registration{NodeTypeDef{
    .name = "compositor.slice_view",
    .doc = "A 2D slice view (axial, coronal, sagittal or any plane) with ray-sample fragments, as radiologists read it.",
    .inputs = {{"volume", {Volume::kType, Labels::kType}, Arity::One},
               {"plane", {Plane::kType}, Arity::Optional},
               {"clip", {Plane::kType}, Arity::Many}},  // and the template's sinks
    .outputs = {{"frame", FrameSource::kType, "renders the slice (the camera is not used)"}},
    .fileParams = {},
    .cache = CachePolicy::Memory,
    .check = check,
    .evaluate = evaluate,
    .ports = [](const NodeSpec& node, const Scene&) { return compositor::ports(node, kTemplate); },
    .schema = [](const NodeSpec& node, const Scene&) { return compositor::schema(node, kTemplate); },
    .implicitFiles = [](const NodeSpec&, const Scene&) { return compositor::shaderFiles({"slice_view.glsl", "fullscreen.vert.glsl"}); },
    .glsl = glsl,
}};

}  // namespace
}  // namespace mgr
