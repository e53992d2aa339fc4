#include "nodes/compositor/surfaces.h"

#include <algorithm>

#include "runtime/base/paths.h"
#include "runtime/gl/debug.h"
#include "runtime/gl/pipeline.h"
#include "runtime/io/mesh_io.h"

namespace mgr {

namespace {

// Layers are made with their programs and GPU buffers: on the GL thread.
const ValueTypeRegistration surfaceType{ValueTypeDef{
    .type = SurfaceLayer::kType,
    .doc = "a mesh on the GPU shaded by surface fragments, with its opacity",
    .madeOn = MadeOn::GlThread,
    .codec = std::nullopt,
    .exporter = std::nullopt,
    .gpu = std::nullopt,
}};

constexpr unsigned kPeelDepthUnit = 0;
constexpr unsigned kOpaqueDepthUnit = 1;
constexpr unsigned kFirstFragmentUnit = 2;
constexpr unsigned kFieldUnit = 31;  // the vertex shader's field: past any fragment's units (GL 4.5 has 48 or more)

}  // namespace

std::string SurfaceLayer::describe() const
{
    return "surface of " + std::to_string(triangles) + " triangles, opacity " + std::to_string(opacity).substr(0, 4);
}

SurfacePass::SurfacePass(std::vector<std::shared_ptr<const SurfaceLayer>> layers, int peels, Clipping clipping)
    : layers_(std::move(layers)), peels_(peels), clipping_(std::move(clipping))
{
    for (const auto& l : layers_) (l->onTop ? onTop_ : l->opaque() ? opaque_ : translucent_) = true;
}

Bounds SurfacePass::bounds() const
{
    glm::dvec3 lo(1e30), hi(-1e30);
    for (const auto& l : layers_) {
        lo = glm::min(lo, l->bounds.center - glm::dvec3(l->bounds.radius));
        hi = glm::max(hi, l->bounds.center + glm::dvec3(l->bounds.radius));
    }
    if (layers_.empty()) return {};
    return {(lo + hi) / 2.0, glm::length(hi - lo) / 2.0 / std::sqrt(3.0)};
}

std::string SurfacePass::describe() const
{
    if (layers_.empty()) return "";
    return std::to_string(layers_.size()) + " surface" + (layers_.size() > 1 ? "s" : "") +
           (translucent_ ? ", " + std::to_string(peels_) + " depth peels" : "");
}

void SurfacePass::drawLayer(const gl::Context& context, const View& view, double time, const SurfaceLayer& layer,
                            const gl::Framebuffer& target, bool opaque, const gl::Framebuffer* previousPeel,
                            const ImportancePass& importance) const
{
    gl::ScopedNode scope(layer.nodeId);
    const gl::Program& p = *layer.program;
    p.set("u_view_projection", glm::mat4(view.projection * view.view));
    p.set("u_eye", glm::vec3(view.eye));
    p.set("u_opacity", opaque ? 1.0f : layer.opacity);
    (layer.clipped ? clipping_ : Clipping{}).apply(p);
    p.set("u_cap_closed", layer.closed && layer.clipped && !clipping_.planes.empty() ? 1 : 0);
    // A texture that is not the target in every unit, read or not: no feedback loop.
    p.set("u_peel", previousPeel ? 1 : 0);
    p.set("u_peel_depth", static_cast<int>(kPeelDepthUnit));
    (previousPeel ? previousPeel->depth() : *targets_.blank).bind(kPeelDepthUnit);
    const bool behindOpaque = !opaque && !layer.onTop;
    p.set("u_behind_opaque", behindOpaque ? 1 : 0);
    p.set("u_opaque_depth", static_cast<int>(kOpaqueDepthUnit));
    (behindOpaque ? targets_.opaque->depth() : *targets_.blank).bind(kOpaqueDepthUnit);
    bindFragments(p, layer.made->generated, layer.data, kFirstFragmentUnit, static_cast<float>(time));
    importance.apply(p, layer.rank());
    // Its own unit, field or none: a sampler3D must not share a unit with the 2D targets.
    p.set("u_field", static_cast<int>(kFieldUnit));
    p.set("u_field_amount", layer.field ? layer.fieldAmount : 0.0f);
    if (layer.field) layer.field->bind(p, "u_field", "u_field_info", kFieldUnit);
    const gl::Pipeline pipeline = layer.onTop ? gl::Pipeline{.blend = gl::Blend::PremultipliedOver, .depth = gl::Depth::Off}
                                              : gl::Pipeline{.depth = gl::Depth::Less};
    gl::draw(context, {.target = &target, .program = &p, .pipeline = pipeline, .vertices = layer.mesh->indexCount, .mesh = &layer.mesh->vertices});
}

void SurfacePass::drawLayers(const gl::Context& context, const View& view, double time, const gl::Framebuffer& target,
                             bool opaque, const gl::Framebuffer* previousPeel, const ImportancePass& importance) const
{
    for (const auto& layer : layers_)
        if (!layer->onTop && layer->opaque() == opaque) drawLayer(context, view, time, *layer, target, opaque, previousPeel, importance);
}

void SurfacePass::drawOnTop(const gl::Context& context, const View& view, double time, const gl::Framebuffer& target,
                            const ImportancePass& importance) const
{
    if (!targets_.blank) targets_.blank = std::make_unique<gl::Texture>(gl::TextureDesc{GL_TEXTURE_2D, GL_R32F, {1, 1, 1}, GL_NEAREST});
    for (const auto& layer : layers_)
        if (layer->onTop) drawLayer(context, view, time, *layer, target, false, nullptr, importance);
    gl::checkErrors("drawing surfaces on top");
}

const SurfaceTargets& SurfacePass::render(const gl::Context& context, const View& view, glm::ivec2 size, double time,
                                          const ImportancePass& importance) const
{
    auto made = [&] { return std::make_unique<gl::Framebuffer>(gl::FramebufferDesc{size, GL_RGBA16F, true}); };
    if (!targets_.blank) targets_.blank = std::make_unique<gl::Texture>(gl::TextureDesc{GL_TEXTURE_2D, GL_R32F, {1, 1, 1}, GL_NEAREST});
    if (!targets_.opaque || targets_.opaque->size() != size) {
        targets_.opaque = made();
        targets_.peels.clear();
        for (int k = 0; k < peels(); ++k) targets_.peels.push_back(made());
    }
    const gl::Clear clear{glm::vec4(0.0f), 1.0f};
    gl::clear(*targets_.opaque, clear);
    if (opaque_) drawLayers(context, view, time, *targets_.opaque, true, nullptr, importance);
    for (int k = 0; k < peels(); ++k) {
        gl::clear(*targets_.peels[k], clear);
        drawLayers(context, view, time, *targets_.peels[k], false, k > 0 ? targets_.peels[k - 1].get() : nullptr, importance);
    }
    gl::checkErrors("drawing surfaces");
    return targets_;
}

unsigned SurfacePass::bindTargets(const gl::Program& p, int slots, unsigned firstUnit) const
{
    targets_.opaque->color().bind(firstUnit);
    targets_.opaque->depth().bind(firstUnit + 1);
    p.set("u_opaque_color", static_cast<int>(firstUnit));
    p.set("u_opaque_depth", static_cast<int>(firstUnit + 1));
    unsigned unit = firstUnit + 2;
    for (int k = 0; k < slots; ++k, unit += 2) {
        const gl::Framebuffer& peel = k < peels() ? *targets_.peels[static_cast<size_t>(k)] : *targets_.opaque;
        peel.color().bind(unit);
        peel.depth().bind(unit + 1);
        p.set("u_peel_color[" + std::to_string(k) + "]", static_cast<int>(unit));
        p.set("u_peel_depth[" + std::to_string(k) + "]", static_cast<int>(unit + 1));
    }
    p.set("u_peels", peels());
    return unit;
}

std::shared_ptr<const gl::Program> mergeProgram(GpuContext& gpu)
{
    const auto dir = shaderDir() / "compositors";
    return gpu.program({{GL_VERTEX_SHADER, readFile(dir / "fullscreen.vert.glsl")}, {GL_FRAGMENT_SHADER, readFile(dir / "layers.frag.glsl")}});
}

namespace {
Bounds boundsOfMesh(const Mesh& m)
{
    const glm::dvec3 lo(m.boundsMin()), hi(m.boundsMax());
    return {(lo + hi) / 2.0, std::max(glm::length(hi - lo) / 2.0, 1e-3)};
}
}  // namespace

std::vector<std::string> surfaceVertexDefines(const NodeContext& c)
{
    if (!c.has("field")) return {};
    return {"MGR_FIELD 1"};
}

std::shared_ptr<SurfaceLayer> makeLayer(NodeContext& c, const std::string& templateName, const PortValuePtr& meshValue)
{
    const auto& mesh = dynamic_cast<const Mesh&>(*meshValue);
    auto layer = std::make_shared<SurfaceLayer>();
    layer->gpu = c.gpu();
    gl::ScopedNode scope(c.id());
    layer->nodeId = c.id();
    std::shared_ptr<const compositor::Program> made = compositor::makeProgram(c, templateName);
    layer->made = made;
    layer->program = compileProgram(*layer->gpu, made->generated, made->request, compositor::vertexFile("surface"), surfaceVertexDefines(c));
    layer->data = uploadData(*layer->gpu, made->generated);
    layer->mesh = layer->gpu->cached<GpuMesh>(meshValue, [](const PortValue& v) { return uploadMesh(static_cast<const Mesh&>(v)); });
    layer->bounds = boundsOfMesh(mesh);
    layer->opacity = static_cast<float>(c.number("opacity"));
    layer->clipped = c.flag("clipped");
    layer->closed = isClosed(mesh);
    layer->importance = mesh.importance;
    layer->bound = boundingSphere(mesh);
    layer->triangles = static_cast<int>(mesh.triangles.size());
    gl::checkErrors("node '" + c.id() + "'");
    return layer;
}

std::vector<std::string> surfaceDefines(const NodeContext& c)
{
    if (!c.has("surfaces")) return {};
    return {"MGR_SURFACES " + std::to_string(c.integer("peels"))};
}

SurfacePass surfacePass(const NodeContext& c)
{
    std::vector<std::shared_ptr<const SurfaceLayer>> layers;
    for (size_t i = 0; i < c.inputCount("surfaces"); ++i) {
        auto layer = std::dynamic_pointer_cast<const SurfaceLayer>(c.input("surfaces", i));
        if (!layer) throw RuntimeError("node '" + c.id() + "': surfaces." + std::to_string(i) + " is not a surface");
        layers.push_back(layer);
    }
    return SurfacePass(std::move(layers), c.integer("peels"), clippingOf(c));
}

}  // namespace mgr
