#pragma once
#include <filesystem>
#include <string>

#include "runtime/model/volume.h"

namespace mgr::test {

struct DicomSeriesOptions {
    std::string uid = "1.2.826.0.1.3680043.2.1125.1.2";
    std::string description = "phantom";
    int number = 1;
    int skipSlice = -1;  // a slice left out: a gap in the series
    std::string prefix = "slice";
};

// Writes an int16 volume as a CT DICOM series, one file per slice, with positions, orientation
// and one series UID, as a scanner would. Debian ships no multi-slice DICOM sample.
void writeDicomSeries(const Volume& volume, const std::filesystem::path& dir, const DicomSeriesOptions& options = {});

}  // namespace mgr::test
