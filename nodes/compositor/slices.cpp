// compositor.slices: the seed's planes drawn back to front and blended, as the reference DVR.
#include <algorithm>
#include <cmath>

#include "nodes/compositor/clipping.h"
#include "nodes/compositor/compositor.h"
#include "nodes/compositor/importance.h"
#include "nodes/compositor/surfaces.h"
#include "runtime/gl/context.h"
#include "runtime/gl/debug.h"
#include "runtime/gl/pipeline.h"
#include "runtime/render/frame.h"
#include "runtime/model/plane.h"
#include "runtime/render/program_state.h"

namespace mgr {
namespace {

enum class Mode { Axis, View };

class SlicesRenderer : public FrameSource {
public:
    compositor::Drawn drawn;
    SurfacePass surfaces;
    ImportancePass importance;
    Clipping clipping;
    int maxPeels = 0;  // the program's MGR_SURFACES (0: no surfaces)
    std::shared_ptr<const gl::Program> merge;
    int planes = 200;
    Mode mode = Mode::Axis;
    float unit = 1.0f;

    std::string describe() const override
    {
        return std::to_string(planes) + (mode == Mode::Axis ? " axis-aligned" : " view-aligned") + " planes" +
               (surfaces.empty() ? "" : ", " + surfaces.describe()) + (importance.empty() ? "" : ", " + importance.describe());
    }
    Bounds bounds() const override { return boundsOf(drawn.frame); }
    Frame render(const FrameRequest& request) const override;

private:
    void setPlanes(const View& v, int count) const;
    unsigned drawSurfaces(const View& v, const gl::Framebuffer& target, double time) const;
};

// Axis-aligned: cut across the texture axis most along the view; back to front (seed L1991).
void SlicesRenderer::setPlanes(const View& v, int count) const
{
    const gl::Program& program = *drawn.program;
    const glm::dmat4 texToWorld = glm::inverse(worldToTexture(drawn.geometry));
    const glm::dvec3 forward = glm::normalize(v.target - v.eye);
    program.set("u_mode", mode == Mode::Axis ? 0 : 1);
    program.set("u_planes", count);
    program.set("u_tex_to_world", glm::mat4(texToWorld));
    if (mode == Mode::View) {
        const Bounds b = bounds();
        const glm::dvec3 right = glm::normalize(glm::cross(forward, glm::dvec3(0, 0, 1)));
        program.set("u_center", glm::vec3(b.center));
        program.set("u_radius", static_cast<float>(b.radius));
        program.set("u_view_dir", glm::vec3(forward));
        program.set("u_right", glm::vec3(right));
        program.set("u_up", glm::vec3(glm::cross(right, forward)));
        program.set("u_plane_normal", glm::vec3(forward));
        program.set("u_plane_spacing", static_cast<float>(2.0 * b.radius / count));
        return;
    }
    int axis = 0;
    double best = -1;
    for (int a = 0; a < 3; ++a) {
        const double along = std::abs(glm::dot(glm::normalize(glm::dvec3(texToWorld[a])), forward));
        if (along > best) best = along, axis = a;
    }
    const glm::dvec3 axisWorld = glm::dvec3(texToWorld[axis]);  // the box's full extent along the axis
    program.set("u_axis", axis);
    program.set("u_reverse", glm::dot(axisWorld, forward) > 0 ? 1 : 0);
    program.set("u_plane_normal", glm::vec3(glm::normalize(axisWorld)));
    program.set("u_plane_spacing", static_cast<float>(glm::length(axisWorld) / count));
}

// Draws the surfaces, merges them where the rays miss the box (the planes merge the rest),
// and binds their targets to the planes' program from unit 1 on; the next free unit.
unsigned SlicesRenderer::drawSurfaces(const View& v, const gl::Framebuffer& target, double time) const
{
    if (!maxPeels) return 1;
    surfaces.render(drawn.gpu->gl(), v, target.size(), time, importance);
    const glm::mat4 inverse = glm::mat4(glm::inverse(v.projection * v.view));
    surfaces.bindTargets(*merge, kMergeSlots, 0);
    merge->set("u_background", glm::vec4(0.0f));
    merge->set("u_only_outside_box", 1);
    merge->set("u_inverse_view_projection", inverse);
    merge->set("u_box_world_to_tex", drawn.box->worldToTex);
    gl::draw(drawn.gpu->gl(), {.target = &target, .program = merge.get(), .pipeline = {.blend = gl::Blend::PremultipliedOver}});
    drawn.program->set("u_inverse_view_projection", inverse);
    drawn.program->set("u_viewport", glm::vec2(target.size()));
    return surfaces.bindTargets(*drawn.program, maxPeels, 1);
}

Frame SlicesRenderer::render(const FrameRequest& request) const
{
    gl::ScopedNode scope(drawn.nodeId);
    const gl::Program& program = *drawn.program;
    gl::Framebuffer target(gl::FramebufferDesc{request.size, GL_RGBA32F, true});
    const View v = makeView(request.camera, bounds(), request.size);
    const glm::vec4 bg = request.background;
    gl::clear(target, {glm::vec4(glm::vec3(bg) * bg.a, bg.a), 1.0f});
    if (!importance.empty()) importance.render(v, request.time);
    const unsigned firstFragmentUnit = drawSurfaces(v, target, request.time);
    program.set("u_view_projection", glm::mat4(v.projection * v.view));
    program.set("u_eye", glm::vec3(v.eye));
    program.set("u_box_world_to_tex", drawn.box->worldToTex);
    // Coarser steps in interaction: fewer planes, each standing for more of the volume.
    const int count = std::max(2, static_cast<int>(planes / std::max(request.stepScale, 0.01f)));
    program.set("u_unit", unit);
    clipping.apply(program);
    setPlanes(v, count);
    drawn.bindFragments(firstFragmentUnit, request.time);
    importance.apply(program, kContextRank);
    gl::draw(drawn.gpu->gl(), {.target = &target,
                               .program = &program,
                               .pipeline = {.blend = gl::Blend::PremultipliedOver},  // back to front
                               .primitive = gl::Primitive::TriangleStrip,
                               .vertices = 4,
                               .instances = count});
    if (surfaces.hasOnTop()) surfaces.drawOnTop(drawn.gpu->gl(), v, request.time, target, importance);
    gl::checkErrors("rendering");
    return frameFrom(target);  // cleared to 1 and not written: no depth
}

std::string glsl(NodeContext& c) { return compositor::glsl(c, "slices", layerDefines(c)); }

void check(NodeContext& c)
{
    checkClipping(c);
    compositor::compileDry(c, "slices", "slices", layerDefines(c));
}

Outputs evaluate(NodeContext& c)
{
    auto r = std::make_shared<SlicesRenderer>();
    r->importance = importancePass(c);
    r->drawn = compositor::draw(c, "slices", "slices", layerDefines(c, &r->importance));
    r->clipping = clippingOf(c);
    if (c.has("surfaces")) {
        r->surfaces = surfacePass(c);
        r->maxPeels = c.integer("peels");
        r->merge = mergeProgram(*r->drawn.gpu);
    }
    r->planes = c.integer("planes");
    r->mode = c.text("mode") == "view" ? Mode::View : Mode::Axis;
    r->unit = static_cast<float>(c.number("unit"));
    return {{"frame", r}};
}

const NodeRegistration registration{NodeTypeDef{
    .name = "compositor.slices",
    .doc = "Back-to-front blended planes (the seed's DVR), with fragments' GLSL.",
    .inputs = {{"volume", {Volume::kType, Labels::kType}, Arity::One},
               {"surfaces", {SurfaceLayer::kType}, Arity::Many},
               {"important", {Mesh::kType, SurfaceLayer::kType, Flashlight::kType}, Arity::Many},
               {"clip", {Plane::kType}, Arity::Many}},  // and the template's sinks
    .outputs = {{"frame", FrameSource::kType, "renders a frame for a camera"}},
    .fileParams = {},
    .cache = CachePolicy::Memory,
    .check = check,
    .evaluate = evaluate,
    .ports = [](const NodeSpec& node, const Scene&) { return compositor::ports(node, "slices"); },
    .schema = [](const NodeSpec& node, const Scene&) { return compositor::schema(node, "slices"); },
    .implicitFiles = [](const NodeSpec&, const Scene&) { return compositor::shaderFiles({"slices.glsl", "slices.vert.glsl", "layers.frag.glsl", "fullscreen.vert.glsl"}); },
    .glsl = glsl,
}};

}  // namespace
}  // namespace mgr
