#pragma once
// Surfaces in a frame. A shader.surface node makes a SurfaceLayer: a mesh on the GPU with the
// program its fragments compose on the surface template (shaders/compositors/surface.glsl) and
// its opacity. A SurfacePass draws a list of layers for a view: the opaque ones (opacity 1)
// into one colour + depth target with the depth test, the translucent ones by depth peeling
// (Everitt 2001) into `peels` targets, nearest first, each behind the previous and in front of
// the opaque depth. Compositors then merge those with what they draw (docs/surfaces.md).
#include <memory>
#include <string>
#include <vector>

#include "nodes/compositor/clipping.h"
#include "nodes/compositor/compositor.h"
#include "nodes/compositor/importance.h"
#include "runtime/gl/objects.h"
#include "runtime/render/camera.h"
#include "runtime/values/gpu_mesh.h"

namespace mgr {

class SurfaceLayer : public PortValue {
public:
    static constexpr PortType kType{"surface"};
    PortType type() const override { return kType; }
    std::string describe() const override;

    std::shared_ptr<GpuContext> gpu;
    std::shared_ptr<const compositor::Program> made;
    std::shared_ptr<const gl::Program> program;
    BoundData data;
    std::shared_ptr<const GpuMesh> mesh;
    Bounds bounds;
    float opacity = 1.0f;
    bool clipped = true;  // the compositor's clips cut it
    bool closed = false;  // a closed mesh: capped where a clip cuts it
    std::shared_ptr<const GpuData> field;  // the vertices move along it with the time (surface.vert.glsl)
    float fieldAmount = 0.0f;
    float fieldReach = 0.0f;  // mm: the most the field moves a vertex for times in [0, 1]
    std::optional<Importance> importance;  // the mesh's shape is important
    Sphere bound;                          // of the mesh where it rests
    bool onTop = false;  // drawn over the compositor's picture without the depth test (contours through occluders)
    std::string nodeId;
    int triangles = 0;

    bool opaque() const { return opacity >= 1.0f; }
    int rank() const { return importance ? importance->rank : kContextRank; }
};

// What one frame of surfaces leaves for the compositor to merge: premultiplied colour and
// window depth (1 where nothing was drawn) of the opaque surfaces and of each peel.
struct SurfaceTargets {
    std::unique_ptr<gl::Framebuffer> opaque;
    std::vector<std::unique_ptr<gl::Framebuffer>> peels;  // nearest first
    std::unique_ptr<gl::Texture> blank;                   // bound where a pass reads no depth
};

class SurfacePass {
public:
    SurfacePass() = default;
    SurfacePass(std::vector<std::shared_ptr<const SurfaceLayer>> layers, int peels, Clipping clipping = {});

    bool empty() const { return layers_.empty(); }
    bool hasOnTop() const { return onTop_; }
    int peels() const { return translucent_ ? peels_ : 0; }
    bool hasOpaque() const { return opaque_; }
    // Draws every layer for the view at `time` into targets of `size`, kept between frames of one
    // size; what the importance pass (rendered for this view) culls of each layer is not drawn.
    const SurfaceTargets& render(const gl::Context& context, const View& view, glm::ivec2 size, double time,
                                 const ImportancePass& importance) const;
    // The on-top layers, over what `target` holds, blended, without the depth test: after the
    // compositor has drawn into it.
    void drawOnTop(const gl::Context& context, const View& view, double time, const gl::Framebuffer& target,
                   const ImportancePass& importance) const;
    // Binds the last render's targets to a program that merges them (u_opaque_color,
    // u_opaque_depth, u_peel_color[k], u_peel_depth[k] for k < slots, u_peels) from texture
    // unit `firstUnit` on; returns the next free unit. Slots the pass does not draw get the
    // opaque target, unread, so that every sampler has a 2D texture.
    unsigned bindTargets(const gl::Program& program, int slots, unsigned firstUnit) const;
    Bounds bounds() const;  // of all layers' meshes
    std::string describe() const;

private:
    void drawLayers(const gl::Context& context, const View& view, double time, const gl::Framebuffer& target, bool opaque,
                    const gl::Framebuffer* previousPeel, const ImportancePass& importance) const;
    void drawLayer(const gl::Context& context, const View& view, double time, const SurfaceLayer& layer, const gl::Framebuffer& target,
                   bool opaque, const gl::Framebuffer* previousPeel, const ImportancePass& importance) const;

    std::vector<std::shared_ptr<const SurfaceLayer>> layers_;
    int peels_ = 0;
    Clipping clipping_;
    bool opaque_ = false, translucent_ = false, onTop_ = false;
    mutable SurfaceTargets targets_;
};

// surface.vert.glsl's switches for a layer node: MGR_FIELD where it has a field to move its
// vertices along (without one, that code is left out: it cost a third of a depth peel).
std::vector<std::string> surfaceVertexDefines(const NodeContext& c);

// A layer node's layer: the program of `templateName` from the node's sinks, the mesh on the
// GPU (once per value), the node's `opacity`.
std::shared_ptr<SurfaceLayer> makeLayer(NodeContext& c, const std::string& templateName, const PortValuePtr& mesh);

// The layers of a compositor's `surfaces` input, its `peels` parameter and its clipping.
SurfacePass surfacePass(const NodeContext& c);
// The template switch for a compositor with `surfaces`: "MGR_SURFACES <peels>" (its slots).
std::vector<std::string> surfaceDefines(const NodeContext& c);

// The full-screen program that merges a pass's targets front to back over a background
// (shaders/compositors/layers.frag.glsl), with as many slots as it has.
std::shared_ptr<const gl::Program> mergeProgram(GpuContext& gpu);
constexpr int kMergeSlots = 8;  // layers.frag.glsl's MGR_MAX_PEELS, and the most `peels` a node takes

}  // namespace mgr
