#pragma once
// A plane in world millimetres (LPS): a point on it and its unit normal. As a clip, it removes
// the side its normal points to (docs/clipping.md).
#include <glm/glm.hpp>

#include <string>

#include "runtime/engine/port.h"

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

}  // namespace mgr
