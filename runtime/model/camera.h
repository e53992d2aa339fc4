#pragma once
// A photo's camera: where each world point (mm, LPS as the volumes) falls on the photo, as
// normalised photo coordinates (p, q) in [0, 1]: p from the photo's left column, q down from its
// top row (Image2D keeps rows top first, so (p, q) are the GL texture coordinates of the photo
// as uploaded). Two kinds (docs/appearance.md, "Photo mapping"):
//  - planar: a pinhole camera, P = K [R | t] (pixels), as a calibration toolbox gives it;
//  - cylinder: the seed's Eqn 7 / Program 12, a photo wrapped around an axis.
// A CPU value: the shader.photo node bakes its numbers into the GLSL it generates.
#include <glm/glm.hpp>

#include <array>
#include <string>

#include "runtime/engine/port.h"

namespace mgr {

enum class CameraKind { Planar, Cylinder };

// The cylinder of Eqn 7 in world mm. `reference` is unit and square to `axis` (unit): the
// direction from the axis to the photo's seam column p = phi (theta = 0).
struct CylinderMap {
    glm::dvec3 origin{0.0};
    glm::dvec3 axis{0.0, 0.0, 1.0};
    glm::dvec3 reference{1.0, 0.0, 0.0};
    double kappa = 0.005;  // photo heights per mm along the axis
    double phi = 0.0;      // turns added to theta / 2 pi
};

class PhotoCamera : public PortValue {
public:
    CameraKind kind = CameraKind::Planar;
    glm::ivec2 photoSize{0};  // pixels; planar only (the cylinder's map is normalised)
    // Planar: world mm (homogeneous) to (p w, q w, 0, w): the calibrated 3 x 4 matrix with the
    // pixel-to-normalised scaling folded in, as the 4 x 4 "model-view-projection" of the seed.
    // Scaled so that w > 0 in front of the camera.
    glm::dmat4 photoFromWorld{1.0};
    glm::dvec3 centre{0.0};   // planar: the camera's centre, world mm
    glm::dvec3 forward{0.0, 0.0, 1.0};  // planar: unit view direction, from the camera into the scene
    CylinderMap cylinder;

    static constexpr PortType kType{"camera"};
    PortType type() const override { return kType; }
    std::string describe() const override;
    std::string probe(double x, double y, double z) const override;

    // (p, q) of a world point. Planar: (0, 0) is the top-left corner of the top-left pixel,
    // so pixel (i, j) of the calibration (centres at integers, OpenCV's convention) is at
    // ((i + 0.5) / w, (j + 0.5) / h).
    glm::dvec2 project(const glm::dvec3& world) const;
    // Whether the photo holds the point: in front of a planar camera and inside the frame.
    bool sees(const glm::dvec3& world) const;
    // The unit direction from the point toward the camera, for the n . v weights: planar, -forward
    // (one direction for the whole photo); cylinder, radially out from the axis (a ring of slit
    // cameras faces every point square on), zero on the axis.
    glm::dvec3 facing(const glm::dvec3& world) const;
};

// Planar cameras from their calibration. Each throws CameraError for a singular camera.
struct Intrinsics {
    glm::dvec2 focal{0.0};   // fx, fy, pixels
    glm::dvec2 centre{0.0};  // cx, cy, pixels
    double skew = 0.0;
    glm::ivec2 size{0};      // photo width and height, pixels
};
struct Pose {
    glm::dvec3 position{0.0}, lookAt{0.0, 0.0, 1.0}, up{0.0, -1.0, 0.0};  // world mm
};
struct CameraError {
    std::string field;  // the parameter at fault: "focal", "look_at", "up", "matrix", "axis", ...
    std::string message;
};
PhotoCamera planarCamera(const Intrinsics& intrinsics, const Pose& pose);
// `rows`: P = K [R | t], three rows of four, world mm to pixels.
using ProjectionRows = std::array<glm::dvec4, 3>;
PhotoCamera planarCamera(const ProjectionRows& rows, glm::ivec2 size);
PhotoCamera cylinderCamera(CylinderMap map);

}  // namespace mgr
