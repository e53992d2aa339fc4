#pragma once
// The orbit camera. Azimuth 0 looks at the patient's face: the camera sits anterior (-y in LPS)
// of the target; azimuth turns counter-clockwise seen from above (+z, superior), elevation
// raises the camera toward +z; up is superior.
#include <glm/glm.hpp>

#include <optional>

#include "runtime/model/volume.h"

namespace mgr {

enum class Projection { Perspective, Orthographic };

struct Camera {
    double azimuth = 0.0;    // degrees
    double elevation = 0.0;  // degrees, clamped to (-89.9, 89.9)
    std::optional<double> distance;       // mm from the target; default frames the bounds
    std::optional<glm::dvec3> target;     // world mm; default the bounds' centre
    double fov = 30.0;                    // vertical, degrees (perspective)
    Projection projection = Projection::Perspective;
};

struct View {
    glm::dmat4 view{1.0};
    glm::dmat4 projection{1.0};
    glm::dvec3 eye{0.0};
    glm::dvec3 target{0.0};
};

// The view of `bounds` through `camera` on a viewport of `size` pixels.
View makeView(const Camera& camera, const Bounds& bounds, glm::ivec2 size);

}  // namespace mgr
