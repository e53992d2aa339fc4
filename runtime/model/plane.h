#pragma once
// A plane in world millimetres (LPS): a point on it and its unit normal. As a clip, it removes
// the side its normal points to (docs/clipping.md).
#include <glm/glm.hpp>

#include <string>
#include <vector>

#include "runtime/engine/port.h"
#include "runtime/model/volume.h"

namespace mgr {

class Plane : public PortValue {
public:
    glm::dvec3 point{0.0};
    glm::dvec3 normal{0.0, 0.0, 1.0};  // unit

    static constexpr PortType kType{"plane"};
    PortType type() const override { return kType; }
    std::string describe() const override;

    // The signed distance (mm) of x from the plane, positive on the normal's side.
    double distance(const glm::dvec3& x) const { return glm::dot(x - point, normal); }
};

// Where the plane crosses the box of a grid's voxel centres: the polygon's corners in order
// around the normal (fewer than 3 when it misses).
std::vector<glm::dvec3> planeInBox(const Plane& plane, const Geometry& grid);

// A view's axes on the plane, as radiologists show the patient planes: axial-like planes (the
// normal most along z) have the patient's left to the right and anterior up (seen from the
// feet); coronal-like ones the left to the right and superior up (seen from the front);
// sagittal-like ones posterior to the right and superior up (seen from the left, nose left).
// Orthonormal, in the plane.
struct PlaneAxes {
    glm::dvec3 right, up;
};
PlaneAxes viewAxes(const Plane& plane);

}  // namespace mgr
