#pragma once
// Pablo's .m3d model files (UNC MIDAG): the subset MGR reads and writes, see docs/medial.md.
#include <filesystem>

#include "runtime/model/medial.h"

namespace mgr {

// The first figure of the model, a quad (slab) figure, as MGR's shrink-wrap rings. Throws
// IoError "file:line: message".
MedialModel readM3d(const std::filesystem::path& file);

// A slab model's atoms (rows 1..n-2 of its rings) as a quad figure with explicit spokes.
void writeM3d(const MedialModel& model, const std::filesystem::path& file);

}  // namespace mgr
