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
    const std::vector<float> f = v.floats();
    const std::ptrdiff_t step[3] = {1, n.x, static_cast<std::ptrdiff_t>(n.x) * n.y};
    float* g = out->as<float>();
    for (int k = 0; k < n.z; ++k)
        for (int j = 0; j < n.y; ++j)
            for (int i = 0; i < n.x; ++i) {
                const glm::ivec3 at{i, j, k};
                const std::ptrdiff_t centre = k * step[2] + j * step[1] + i;
                glm::dvec3 gi;
                for (int a = 0; a < 3; ++a) {
                    // One-sided at the border: the difference spans what exists.
                    const int lo = at[a] > 0 ? 1 : 0, hi = at[a] < n[a] - 1 ? 1 : 0;
                    gi[a] = lo + hi == 0 ? 0.0 : (double(f[centre + hi * step[a]]) - f[centre - lo * step[a]]) / (lo + hi);
                }
                const glm::vec3 gw = glm::vec3(toWorld * gi);
                g[3 * centre] = gw.x;
                g[3 * centre + 1] = gw.y;
                g[3 * centre + 2] = gw.z;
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
