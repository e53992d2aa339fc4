#pragma once
// Label tables: names and colors of label values, in the text layouts atlases ship, and
// mricron's binary .lut color tables.
#include <array>
#include <filesystem>

#include "runtime/model/volume.h"

namespace mgr {

// Text, one label per line; '#' starts a comment. Accepted lines:
//   "1 Precentral_L 2001"              AAL: value, name, the atlas' code
//   "1 Precentral_L"                   value, name
//   "1 liver 0.8 0.2 0.2 [1]" or 0-255 value, name, RGB[A] (3D Slicer's color tables)
//   "1 255 0 0 1 1 1 \"liver\""         ITK-SNAP: value, RGB, alpha, visibility, mesh, quoted name
LabelTable readLabelTable(const std::filesystem::path& path);

// 256 RGB colors, index = value.
using ColorLut = std::array<glm::vec3, 256>;
ColorLut readColorLut(const std::filesystem::path& path);

// Colors each entry of `table` by its value's lut color (values 1-255; 0 stays as it is).
void applyLut(LabelTable& table, const ColorLut& lut);

bool isColorLutFile(const std::filesystem::path& path);

}  // namespace mgr
