#pragma once
// A NIfTI-1 header's orientation, read the way FSL and nibabel read it: the sform when
// sform_code > 0, else the qform when qform_code > 0, else the Analyze default (nibabel's base
// affine: x flipped, the grid centred). ITK 5.2 prefers the qform, which places atlases whose
// qform is broken and whose sform is right (JHU, HarvardOxford) wrongly; MGR reads the header
// itself and replaces ITK's geometry.
#include <filesystem>
#include <optional>
#include <string>

#include "runtime/model/volume.h"

namespace mgr {

struct NiftiOrientation {
    Geometry geometry;  // LPS, as every other format: the NIfTI (RAS) x and y negated
    std::string method;  // "sform (code 4)", "qform (code 1)", "neither sform nor qform: Analyze default"
};

// Nothing for a file that is not a NIfTI-1 single file or pair (.nii, .nii.gz, .hdr): NIfTI-2
// and anything else are left to ITK. Throws IoError for a header that cannot be read.
std::optional<NiftiOrientation> readNiftiOrientation(const std::filesystem::path& path);

// The 348 header bytes as NIfTI-1 defines them, in the file's byte order.
std::optional<NiftiOrientation> niftiOrientation(const unsigned char* header, std::size_t bytes);

}  // namespace mgr
