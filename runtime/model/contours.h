#pragma once
// Closed planar contours (an RT Structure Set's ROI) filled on a voxel grid (docs/radiotherapy.md).
//
// The contours must lie in planes of the grid's slices along one of its axes (axial contours on
// an axial CT or dose grid: the usual case). A voxel is inside when its centre lies inside an
// odd number of the contours of the nearest contour plane (nested contours are holes, as DICOM
// draws them). Each plane stands for a slab reaching half way to its neighbours, but no further
// than half the ROI's usual plane spacing (its median), so a gap in the contours stays a gap; a
// lone plane covers the slice it lies in.
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <vector>

#include "runtime/model/volume.h"

namespace mgr {

class ContourError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

using Contour = std::vector<glm::dvec3>;  // world mm, closed (the last point joins the first)

// Calls inside(voxel index) once for every voxel inside. ContourError when a contour is not
// flat along any of the grid's axes (an oblique plane: resample the reference first).
void fillContours(const std::vector<Contour>& contours, const Geometry& grid, const std::function<void(std::size_t)>& inside);

}  // namespace mgr
