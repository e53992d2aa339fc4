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

// What ITK 5.2's NIfTI reader would abort on (vnl asserts its matrices finite) or misread,
// checked before ITK opens the file: dim[0] outside 1..7, a dimension below 1, a non-finite
// pixdim, qform (when qform_code > 0), sform (when sform_code > 0) or scaling. "" when none,
// or when the bytes are not a NIfTI-1 header.
std::string niftiHeaderProblem(const unsigned char* header, std::size_t bytes);
// The same for a file; throws IoError naming it.
void checkNiftiHeader(const std::filesystem::path& path);

// The 348 header bytes as NIfTI-1 defines them, in the file's byte order.
std::optional<NiftiOrientation> niftiOrientation(const unsigned char* header, std::size_t bytes);

}  // namespace mgr
