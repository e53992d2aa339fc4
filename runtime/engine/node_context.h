#pragma once
// What a node's evaluate() sees: its parameters (with schema defaults), its resolved files, its
// inputs, and a way to report bad input at the right line. Only GL nodes ask for the GPU.
#include <glm/glm.hpp>

#include <filesystem>
#include <functional>
#include <memory>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "runtime/engine/graph.h"
#include "runtime/engine/scene.h"

namespace mgr {

class GpuContext;  // runtime/render/gpu_context.h
struct RigidMotion;  // runtime/model/volume.h
// The GL context for nodes that need one: made or found when first asked for.
using GpuProvider = std::function<std::shared_ptr<GpuContext>()>;

using InputValues = std::map<std::string, std::vector<PortValuePtr>>;  // by parameter key

class NodeContext {
public:
    NodeContext(const Scene& scene, const NodeSpec& node, const SchemaRegistry& schemas, InputValues inputs = {});

    const NodeSpec& node() const { return node_; }
    const Scene& scene() const { return scene_; }
    const std::string& id() const { return node_.id; }

    // True when the scene (or --set) gives the parameter; defaults do not count.
    bool has(const std::string& path) const;
    // The parameter, else its schema default. A parameter with neither is MGR's bug: RuntimeError.
    const Json& param(const std::string& path) const;
    double number(const std::string& path) const;
    int integer(const std::string& path) const;
    bool flag(const std::string& path) const;
    std::string text(const std::string& path) const;
    glm::dvec3 vec3(const std::string& path) const;
    glm::ivec3 ivec3(const std::string& path) const;
    // The node's `transform` (schemas/common.schema.json), if the scene gives one.
    std::optional<RigidMotion> transform() const;

    // A file parameter resolved against the scene's folder (absolute paths stay as they are).
    std::filesystem::path file(const std::string& path) const;

    std::size_t inputCount(const std::string& key) const;
    const PortValuePtr& input(const std::string& key, std::size_t index = 0) const;
    template <class T> const T& inputAs(const std::string& key, std::size_t index = 0) const
    {
        const T* value = dynamic_cast<const T*>(input(key, index).get());
        if (!value) throw RuntimeError("node '" + id() + "': input '" + key + "' has an unexpected type");
        return *value;
    }

    // A SceneError at the parameter's line; `field` may be empty for the node itself.
    SceneError error(const std::string& field, const std::string& message) const;

    // The evaluator's GL context (compositors). RuntimeError when the caller gave none.
    std::shared_ptr<GpuContext> gpu() const;
    void setGpu(GpuProvider provider) { gpu_ = std::move(provider); }

private:
    const Scene& scene_;
    const NodeSpec& node_;
    const SchemaRegistry& schemas_;
    InputValues inputs_;
    GpuProvider gpu_;
};

}  // namespace mgr
