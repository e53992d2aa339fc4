#pragma once
// Importance in a compositor (docs/importance.md): the important shapes it draws as surfaces
// or lists under `important`, its flashlights and its cast shadow. Each frame, before the
// compositor draws, the pass renders every shape's importance map from its source for the
// frame's camera and time (the shapes move with their fields: dynamic importance, nothing
// rebuilt); then it sets shaders/lib/importance.glsl's uniforms in each program that draws,
// with the rank of what that program draws.
#include <memory>
#include <string>
#include <vector>

#include "runtime/engine/node_context.h"
#include "runtime/gl/objects.h"
#include "runtime/model/importance.h"
#include "runtime/render/camera.h"
#include "runtime/render/gpu_context.h"
#include "runtime/values/gpu_mesh.h"

namespace mgr {

constexpr int kMaxImportant = 4;    // shaders/lib/importance.glsl's MGR_MAX_IMPORTANT
constexpr int kMaxFlashlights = 4;  // and MGR_MAX_FLASHLIGHTS
constexpr int kImportanceMapSize = 1024;

// An important shape on the GPU: its mesh, its importance, a sphere that bounds it wherever
// its field moves it, and that field.
struct ImportantShape {
    std::shared_ptr<const GpuMesh> mesh;
    Importance importance;
    Sphere bound;
    std::shared_ptr<const GpuData> field;
    float fieldAmount = 0.0f;
    std::string nodeId;
};

// The compositor's `shadow`: a light whose shadow behind the important shapes darkens the scene.
struct CastShadow {
    bool on = false;
    glm::dvec3 light{0.0};  // world mm
    float darkness = 0.5f;
};

class ImportancePass {
public:
    ImportancePass() = default;
    ImportancePass(std::shared_ptr<GpuContext> gpu, std::vector<ImportantShape> shapes, std::vector<Flashlight> flashlights,
                   CastShadow shadow);

    bool empty() const { return shapes_.empty() && flashlights_.empty(); }
    // Renders the maps for the view at the time: before anything of the frame is drawn.
    void render(const View& view, double time) const;
    // Sets the uniforms and binds the maps (texture units kFirstUnit on) for what has `rank`
    // (kContextRank: the volume and unimportant surfaces). An empty pass culls nothing.
    void apply(const gl::Program& program, int rank) const;
    std::string describe() const;
    // The template switches for this pass: "MGR_IMPORTANCE <shapes>", "MGR_FLASHLIGHTS <count>".
    std::vector<std::string> defines() const;

    static constexpr unsigned kFirstUnit = 40;  // past every fragment's and layer's units

private:
    void renderMap(const gl::Framebuffer& target, const glm::dmat4& viewProjection, const glm::dvec3& source,
                   const std::vector<const ImportantShape*>& shapes, double time) const;

    std::shared_ptr<GpuContext> gpu_;
    std::vector<ImportantShape> shapes_;
    std::vector<Flashlight> flashlights_;
    CastShadow shadow_;
    std::shared_ptr<const gl::Program> mapProgram_;
    mutable std::vector<std::unique_ptr<gl::Framebuffer>> maps_;
    mutable std::unique_ptr<gl::Framebuffer> lightMap_;
    mutable std::vector<glm::mat4> viewProjections_;
    mutable std::vector<glm::vec3> sources_, flashSources_;
    mutable glm::vec3 eye_{0.0f};
    mutable glm::mat4 lightViewProjection_{1.0f};
    mutable std::unique_ptr<gl::Texture> blank_;
};

// The compositor's important shapes (its `surfaces` that draw an important shape, then its
// `important` list), flashlights and `shadow`; a SceneError at `important` for too many.
ImportancePass importancePass(NodeContext& c);
// The template switches the dry pass (`mgr validate`, `mgr glsl`) can tell from the lists.
std::vector<std::string> importanceDefines(const NodeContext& c);
// A volume compositor's template switches: surfaceDefines, and the importance pass's (the dry
// pass's guess without one).
std::vector<std::string> layerDefines(const NodeContext& c, const ImportancePass* importance = nullptr);

}  // namespace mgr
