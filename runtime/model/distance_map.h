#pragma once
// Exact squared Euclidean distance maps on a voxel grid, in time linear in the voxels (Felzenszwalb
// and Huttenlocher, "Distance transforms of sampled functions", 2012: the lower envelope of
// parabolas, one axis at a time).
#include <glm/glm.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace mgr {

// For each voxel of a grid of `size` (x fastest), the squared distance to the nearest voxel whose
// mask value is `target`, one index step along axis a counting `step[a]` (millimetres, or any
// unit). Where no voxel is the target, every distance is +infinity.
std::vector<float> squaredDistanceMap(std::span<const std::uint8_t> mask, glm::ivec3 size, glm::dvec3 step,
                                      std::uint8_t target);

}  // namespace mgr
