// image.gradient: central differences of a scalar volume, in world axes, data units per mm.
#include <algorithm>

#include "runtime/engine/node_context.h"
#include "runtime/model/volume.h"

namespace mgr {
namespace {

Outputs evaluate(NodeContext& c)
{
    const auto& v = c.inputAs<Volume>("source");
    if (v.components != 1) throw c.error("source", "the gradient of a " + std::to_string(v.components) + "-component volume");
    auto out = std::make_shared<Volume>(Volume::allocate(v.geometry, ScalarType::F32, 3));
    out->units = v.units.empty() ? "per mm" : v.units + "/mm";
    // Index-space differences (per voxel) to world-space ones (per mm): g_world = (D S)^-T g_index.
    const glm::dmat3 indexToWorld = v.geometry.direction * glm::dmat3(glm::dvec3(v.geometry.spacing.x, 0, 0),
                                                                     glm::dvec3(0, v.geometry.spacing.y, 0),
                                                                     glm::dvec3(0, 0, v.geometry.spacing.z));
    const glm::dmat3 toWorld = glm::transpose(glm::inverse(indexToWorld));
    const glm::ivec3 n = v.geometry.size;
    float* g = out->as<float>();
    for (int k = 0; k < n.z; ++k)
        for (int j = 0; j < n.y; ++j)
            for (int i = 0; i < n.x; ++i) {
                // One-sided at the border: the difference spans what exists.
                auto diff = [&](glm::ivec3 lo, glm::ivec3 hi) {
                    lo = glm::clamp(lo, glm::ivec3(0), n - 1);
                    hi = glm::clamp(hi, glm::ivec3(0), n - 1);
                    const int span = std::max(1, (hi - lo).x + (hi - lo).y + (hi - lo).z);
                    return (v.at(v.index(hi.x, hi.y, hi.z)) - v.at(v.index(lo.x, lo.y, lo.z))) / span;
                };
                const glm::dvec3 gi{diff({i - 1, j, k}, {i + 1, j, k}), diff({i, j - 1, k}, {i, j + 1, k}),
                                    diff({i, j, k - 1}, {i, j, k + 1})};
                const glm::vec3 gw = glm::vec3(toWorld * gi);
                const size_t at = 3 * v.index(i, j, k);
                g[at] = gw.x;
                g[at + 1] = gw.y;
                g[at + 2] = gw.z;
            }
    out->computeRange();
    return {{"gradient", out}};
}

const NodeRegistration registration{NodeTypeDef{
    .name = "image.gradient",
    .doc = "Precomputed gradient of a volume (3 float components, per mm).",
    .inputs = {{"source", {Volume::kType}, Arity::One}},
    .outputs = {{"gradient", Volume::kType, "data units per mm along x, y, z"}},
    .fileParams = {},
    .cache = CachePolicy::Disk,
    .check = {},
    .evaluate = evaluate,
}};

}  // namespace
}  // namespace mgr
