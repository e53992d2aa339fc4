#pragma once
// The surface of one label: marching cubes on its voxels (the 0.5 level between inside and
// outside voxel centres), in world millimetres, wound and with normals facing out.
#include <optional>

#include "runtime/model/mesh.h"
#include "runtime/model/volume.h"

namespace mgr {

// Nothing when no voxel has the value. Throws RuntimeError if ITK fails.
std::optional<Mesh> labelSurface(const Labels& labels, int value);

}  // namespace mgr
