#pragma once
#include <filesystem>

#include "runtime/model/volume.h"

namespace mgr::test {

// Writes an int16 volume as a CT DICOM series, one file per slice, with positions, orientation
// and one series UID, as a scanner would. Debian ships no multi-slice DICOM sample.
void writeDicomSeries(const Volume& volume, const std::filesystem::path& dir);

}  // namespace mgr::test
