// compositor.surface: shader.surface layers alone, opaque by the depth test and translucent by
// depth peeling, merged front to back over the background.
#include "nodes/compositor/clipping.h"
#include "nodes/compositor/surfaces.h"
#include "runtime/model/plane.h"
#include "runtime/base/paths.h"
#include "runtime/engine/node_context.h"
#include "runtime/gl/debug.h"
#include "runtime/gl/pipeline.h"
#include "runtime/render/frame.h"
#include "runtime/render/gpu_context.h"

namespace mgr {
namespace {

class SurfaceRenderer : public FrameSource {
public:
    std::shared_ptr<GpuContext> gpu;
    std::shared_ptr<const gl::Program> merge;
    SurfacePass pass;
    ImportancePass importance;  // ranks among its important surfaces
    std::string nodeId;
    mutable std::unique_ptr<gl::Framebuffer> target;

    std::string describe() const override { return pass.describe(); }
    Bounds bounds() const override { return pass.bounds(); }
    Frame render(const FrameRequest& request) const override;
};

Frame SurfaceRenderer::render(const FrameRequest& request) const
{
    gl::ScopedNode scope(nodeId);
    const View v = makeView(request.camera, bounds(), request.size);
    if (!importance.empty()) importance.render(v, request.time);
    pass.render(gpu->gl(), v, request.size, request.time, importance);
    if (!target || target->size() != request.size)
        target = std::make_unique<gl::Framebuffer>(gl::FramebufferDesc{request.size, GL_RGBA32F, true});
    const gl::Program& p = *merge;
    pass.bindTargets(p, kMergeSlots, 0);
    p.set("u_background", request.background);
    p.set("u_only_outside_box", 0);
    gl::draw(gpu->gl(), {.target = target.get(), .program = &p, .pipeline = {.depth = gl::Depth::Always}});
    if (pass.hasOnTop()) pass.drawOnTop(gpu->gl(), v, request.time, *target, importance);
    gl::checkErrors("merging surfaces");
    return frameFrom(*target);
}

Outputs evaluate(NodeContext& c)
{
    auto r = std::make_shared<SurfaceRenderer>();
    r->gpu = c.gpu();
    r->nodeId = c.id();
    r->pass = surfacePass(c);
    r->merge = mergeProgram(*r->gpu);
    r->importance = importancePass(c);
    return {{"frame", r}};
}

const NodeRegistration registration{NodeTypeDef{
    .name = "compositor.surface",
    .doc = "Surfaces alone: opaque by the depth test, translucent by depth peeling, front to back.",
    .inputs = {{"surfaces", {SurfaceLayer::kType}, Arity::Many}, {"clip", {Plane::kType}, Arity::Many}},
    .outputs = {{"frame", FrameSource::kType, "renders a frame for a camera"}},
    .fileParams = {},
    .cache = CachePolicy::Memory,
    .check = checkClipping,
    .evaluate = evaluate,
    .implicitFiles = [](const NodeSpec&, const Scene&) {
        return std::vector<std::filesystem::path>{shaderDir() / "compositors" / "layers.frag.glsl",
                                                  shaderDir() / "compositors" / "fullscreen.vert.glsl"};
    },
}};

}  // namespace
}  // namespace mgr
