#pragma once
// Cameras. The orbit camera: azimuth 0 looks at the patient's face (the camera sits anterior,
// -y in LPS, of the target); azimuth turns counter-clockwise seen from above (+z, superior),
// elevation raises the camera toward +z; up is superior. A posed camera (an endoscope, a
// named view inside the anatomy) is a position, a forward direction and an up direction.
#include <glm/glm.hpp>

#include <optional>

#include "runtime/model/volume.h"

namespace mgr {

enum class Projection { Perspective, Orthographic };

// Forward and up are unit length and square to each other.
struct ViewPose {
    glm::dvec3 position{0.0};
    glm::dvec3 forward{0, 1, 0};
    glm::dvec3 up{0, 0, 1};
    bool operator==(const ViewPose&) const = default;
};

struct Camera {
    double azimuth = 0.0;    // degrees
    double elevation = 0.0;  // degrees, clamped to (-89.9, 89.9)
    std::optional<double> distance;       // mm from the target; default frames the bounds
    std::optional<glm::dvec3> target;     // world mm; default the bounds' centre
    double fov = 30.0;                    // vertical, degrees (perspective)
    Projection projection = Projection::Perspective;
    std::optional<ViewPose> pose;             // when set, the camera is posed: the orbit is unused
    bool operator==(const Camera&) const = default;
};

struct View {
    glm::dmat4 view{1.0};
    glm::dmat4 projection{1.0};
    glm::dvec3 eye{0.0};
    glm::dvec3 target{0.0};  // the orbit's target; for a pose, the point ahead nearest the bounds' centre
};

// The view of `bounds` through `camera` on a viewport of `size` pixels.
View makeView(const Camera& camera, const Bounds& bounds, glm::ivec2 size);

// The pose `camera` has for `bounds` (an orbit camera's eye, looking at its target, up superior).
ViewPose poseOf(const Camera& camera, const Bounds& bounds);

// The orbit camera that best matches `camera`: the same eye and field of view, orbiting the
// point it looks at (a pose's roll is lost: an orbit's up is superior). For the viewer, whose
// mouse moves orbits.
Camera orbitOf(const Camera& camera, const Bounds& bounds);

// A pose looking from `position` along `direction` (any length but 0) with `up` made square to
// it. Nullopt when the direction is 0 or along `up`.
std::optional<ViewPose> makePose(glm::dvec3 position, glm::dvec3 direction, glm::dvec3 up);

}  // namespace mgr
