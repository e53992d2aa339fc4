// compositor.surface: shader.surface layers alone, opaque by the depth test and translucent by
// depth peeling, merged front to back over the background.
#include "nodes/compositor/surfaces.h"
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
    const SurfaceTargets& t = pass.render(gpu->gl(), v, request.size);
    if (!target || target->size() != request.size)
        target = std::make_unique<gl::Framebuffer>(gl::FramebufferDesc{request.size, GL_RGBA32F, true});
    const gl::Program& p = *merge;
    t.opaque->color().bind(0);
    t.opaque->depth().bind(1);
    p.set("u_opaque_color", 0);
    p.set("u_opaque_depth", 1);
    for (int k = 0; k < pass.peels(); ++k) {
        const unsigned unit = 2 + 2 * static_cast<unsigned>(k);
        t.peels[static_cast<size_t>(k)]->color().bind(unit);
        t.peels[static_cast<size_t>(k)]->depth().bind(unit + 1);
        p.set("u_peel_color[" + std::to_string(k) + "]", static_cast<int>(unit));
        p.set("u_peel_depth[" + std::to_string(k) + "]", static_cast<int>(unit + 1));
    }
    p.set("u_peels", pass.peels());
    p.set("u_background", request.background);
    gl::draw(gpu->gl(), {.target = target.get(), .program = &p, .pipeline = {.depth = gl::Depth::Always}});
    gl::checkErrors("merging surfaces");
    return frameFrom(*target);
}

Outputs evaluate(NodeContext& c)
{
    auto r = std::make_shared<SurfaceRenderer>();
    r->gpu = c.gpu();
    r->nodeId = c.id();
    r->pass = surfacePass(c);
    const auto dir = shaderDir() / "compositors";
    r->merge = r->gpu->program({{GL_VERTEX_SHADER, readFile(dir / "fullscreen.vert.glsl")},
                                {GL_FRAGMENT_SHADER, readFile(dir / "layers.frag.glsl")}});
    return {{"frame", r}};
}

const NodeRegistration registration{NodeTypeDef{
    .name = "compositor.surface",
    .doc = "Surfaces alone: opaque by the depth test, translucent by depth peeling, front to back.",
    .inputs = {{"surfaces", {SurfaceLayer::kType}, Arity::Many}},
    .outputs = {{"frame", FrameSource::kType, "renders a frame for a camera"}},
    .fileParams = {},
    .cache = CachePolicy::Memory,
    .check = {},
    .evaluate = evaluate,
    .implicitFiles = [](const NodeSpec&, const Scene&) {
        return std::vector<std::filesystem::path>{shaderDir() / "compositors" / "layers.frag.glsl",
                                                  shaderDir() / "compositors" / "fullscreen.vert.glsl"};
    },
}};

}  // namespace
}  // namespace mgr
