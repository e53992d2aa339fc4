#pragma once
// DICOM RT Structure Sets (RTSTRUCT), read through DCMTK's dcmrt: each ROI's name, number,
// display colour and closed planar contours in patient coordinates (LPS mm, as the images).
#include <glm/glm.hpp>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mgr {

struct RtRoi {
    int number = 0;                   // ROI Number (3006,0022): the label value MGR gives it
    std::string name;                 // ROI Name (3006,0026)
    std::optional<glm::vec3> color;   // ROI Display Color (3006,002A), in [0, 1]
    std::vector<std::vector<glm::dvec3>> contours;  // CLOSED_PLANAR only, world mm
    std::size_t otherContours = 0;    // POINT, OPEN_PLANAR, OPEN_NONPLANAR: no area to fill
};

struct RtStructureSet {
    std::string label;                // Structure Set Label (3006,0002)
    std::vector<RtRoi> rois;          // in the StructureSetROISequence's order
    const RtRoi* find(const std::string& name) const;
};

// Throws IoError naming the file: not DICOM, not an RT Structure Set, truncated, contour data
// whose length is not a multiple of 3, a contour that names an ROI the set does not define.
RtStructureSet readStructureSet(const std::filesystem::path& path);

}  // namespace mgr
