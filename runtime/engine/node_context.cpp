#include "runtime/engine/node_context.h"

#include "runtime/base/text.h"
#include "runtime/model/volume.h"

namespace mgr {

NodeContext::NodeContext(const Scene& scene, const NodeSpec& node, const SchemaRegistry& schemas, InputValues inputs)
    : scene_(scene), node_(node), schemas_(schemas), inputs_(std::move(inputs))
{
}

bool NodeContext::has(const std::string& path) const
{
    const Json* v = jsonAt(node_.params, split(path, '.'));
    return v && !v->is_null();
}

const Json& NodeContext::param(const std::string& path) const
{
    const auto segments = split(path, '.');
    if (const Json* v = jsonAt(node_.params, segments); v && !v->is_null()) return *v;
    if (const Json* d = schemas_.defaultAt(node_.schemaKey, segments)) return *d;
    throw RuntimeError("node '" + id() + "' (" + node_.type + "): parameter '" + path +
                       "' is neither given nor defaulted by its schema");
}

double NodeContext::number(const std::string& path) const { return param(path).get<double>(); }
int NodeContext::integer(const std::string& path) const { return param(path).get<int>(); }
bool NodeContext::flag(const std::string& path) const { return param(path).get<bool>(); }
std::string NodeContext::text(const std::string& path) const { return param(path).get<std::string>(); }

glm::dvec3 NodeContext::vec3(const std::string& path) const
{
    const Json& v = param(path);
    return {v.at(0).get<double>(), v.at(1).get<double>(), v.at(2).get<double>()};
}

std::optional<RigidMotion> NodeContext::transform() const
{
    if (!has("transform")) return std::nullopt;
    RigidMotion motion{vec3("transform.translate"), vec3("transform.rotate"), std::nullopt};
    if (has("transform.center")) motion.center = vec3("transform.center");
    return motion;
}

glm::ivec3 NodeContext::ivec3(const std::string& path) const
{
    const Json& v = param(path);
    return {v.at(0).get<int>(), v.at(1).get<int>(), v.at(2).get<int>()};
}

std::filesystem::path NodeContext::file(const std::string& path) const
{
    const std::filesystem::path written = text(path);
    return written.is_absolute() ? written : (scene_.dir / written).lexically_normal();
}

std::size_t NodeContext::inputCount(const std::string& key) const
{
    const auto it = inputs_.find(key);
    return it == inputs_.end() ? 0 : it->second.size();
}

const PortValuePtr& NodeContext::input(const std::string& key, std::size_t index) const
{
    const auto it = inputs_.find(key);
    if (it == inputs_.end() || index >= it->second.size())
        throw RuntimeError("node '" + id() + "': input '" + key + "' was not evaluated");
    return it->second[index];
}

std::shared_ptr<GpuContext> NodeContext::gpu() const
{
    if (!gpu_) throw RuntimeError("node '" + id() + "' needs GL, and this command gives it none");
    return gpu_();
}

SceneError NodeContext::error(const std::string& field, const std::string& message) const
{
    return scene_.error(node_, field, message);
}

}  // namespace mgr
