#pragma once
// Reading and writing volumes: every format ITK reads (NIfTI, NRRD, MetaImage, DICOM files and
// series folders), and headerless raw files laid out as the seed's loader had them.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "runtime/io/segmentation.h"
#include "runtime/model/volume.h"

namespace mgr {

// What a volume file says about itself, read without its voxels.
struct VolumeInfo {
    Geometry geometry;
    int components = 1;
    ScalarType scalar = ScalarType::F32;
    std::string format;    // "NIfTI", "NRRD", "MetaImage", "DICOM series", ...
    std::size_t files = 1; // slices of a DICOM series
    std::string units;     // "HU" when the file says it is CT
    std::optional<Window> window;  // from the file's own metadata, when it has one
    std::optional<double> doseScaling;  // DICOM RT dose: Gy per stored unit (3004,000E)
    std::string orientation;  // NIfTI: which transform placed the grid (sform, qform or neither)
    std::string series;       // DICOM: the series read, as DicomSeries::summary() words it
    std::vector<Segment> segments;  // 3D Slicer's Segment<N>_* keys (a .seg.nrrd); its layers are the components
    std::uint64_t dataBytes() const;
};

// Header only. Throws IoError naming the file: unreadable, unknown format, more than 3-D,
// truncated (expected vs actual bytes), or too large to load. A folder or a DICOMDIR holds
// DICOM series: `series` picks one (UID, description or number; see chooseSeries), and may be
// empty only when there is one.
VolumeInfo readVolumeInfo(const std::filesystem::path& path, const std::string& series = {});

// The whole volume, in its native voxel type; range computed.
Volume readVolume(const std::filesystem::path& path, const std::string& series = {});

// The DICOM series of a folder or DICOMDIR, one summary line each; empty for other files.
std::vector<std::string> listDicomSeries(const std::filesystem::path& path);

// Writes by extension (.nrrd, .nhdr, .nii, .nii.gz, .mha, .mhd) through a temporary file and a
// rename; a failed write leaves no file. The window, if any, is stored as metadata, and so are
// `keys` (NRRD key/value pairs, MetaImage fields).
void writeVolume(const Volume& volume, const std::filesystem::path& path,
                 const std::map<std::string, std::string>& keys = {});

enum class ByteOrder { Little, Big };

// A headerless grid: component fastest, then x, y, z (seed L7162-7276).
struct RawLayout {
    glm::ivec3 size{0};
    int components = 1;
    ScalarType scalar = ScalarType::U16;
    glm::dvec3 spacing{1.0};
    glm::dvec3 origin{0.0};
    ByteOrder byteOrder = ByteOrder::Little;
    // Where the voxels start: at `headerBytes` from the start, or, when `headerFromEnd` is set,
    // wherever the last size*components*bytes of the file begin (the seed's
    // MGR_SKIP_HEADER_FLAG, which counts back from the end).
    std::uint64_t headerBytes = 0;
    bool headerFromEnd = false;

    std::uint64_t dataBytes() const;
};

// Checks the file's size against the layout; IoError with expected vs actual bytes.
std::uint64_t rawDataOffset(const std::filesystem::path& path, const RawLayout& layout);
Volume readRawVolume(const std::filesystem::path& path, const RawLayout& layout);

// "256 x 256 x 108 x 1 int16"
std::string layoutText(const glm::ivec3& size, int components, ScalarType scalar);

}  // namespace mgr
