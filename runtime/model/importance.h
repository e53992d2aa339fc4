#pragma once
// Importance (docs/importance.md; seed §4.2, Programs 16-19): an important shape is never
// hidden. What lies between it and the camera, inside its "importance shadow", is culled: the
// shadow cast from a source on the far side of the shape, the camera reflected through the
// shape's centre (R = 2C - P) and optionally moved toward C (a wider frustum, more cut away).
// Ranks order several shapes: a shape is culled only inside the shadows of shapes of a lower
// rank. A flashlight is a sphere that culls the same way without any segmentation.
#include <glm/glm.hpp>

#include <optional>
#include <string>

#include "runtime/engine/port.h"

namespace mgr {

class Mesh;

// What a shape's `importance` block says.
struct Importance {
    int rank = 1;               // 1: the most important, never culled
    bool keepInterior = false;  // the seed's flipped test: the shape's inside is not culled
    double zoom = 0.0;          // [0, 1): the source moves this far from R toward C
};

// The rank of what is not important (the volume's samples, context surfaces): culled by all.
constexpr int kContextRank = 1 << 20;

// The importance source: the camera P reflected through the centre C (R = 2C - P), moved
// `zoom` of the way toward C.
glm::dvec3 importanceSource(const glm::dvec3& centre, const glm::dvec3& eye, double zoom);

// A sphere that bounds a shape: its centre of volume (a closed mesh; the vertices' mean when
// the volume is 0) and the largest distance from there to a vertex.
struct Sphere {
    glm::dvec3 centre{0.0};
    double radius = 0.0;
};
Sphere boundingSphere(const Mesh& mesh);

// The perspective from `source` that frames `bound` (a square map): the importance map's
// projection. `source` must lie outside the sphere.
glm::dmat4 shadowViewProjection(const glm::dvec3& source, const Sphere& bound);

// Whether the segment from `source` to x passes through the sphere, and how far along it x is
// past its first (`behindNear`) and its last (`behindFar`) crossing, in mm; negative before.
struct SphereShadow {
    bool crosses = false;
    double behindNear = -1.0, behindFar = -1.0;
    double offAxis = 0.0;  // the line's distance from the sphere's centre, mm
};
SphereShadow sphereShadow(const glm::dvec3& source, const Sphere& sphere, const glm::dvec3& x);

// shape.flashlight's value: a sphere that culls what lies between it and the camera.
class Flashlight : public PortValue {
public:
    static constexpr PortType kType{"flashlight"};
    PortType type() const override { return kType; }
    std::string describe() const override;

    glm::dvec3 centre{0.0};
    double radius = 10.0;  // mm
    double edge = 0.0;     // mm of the cone's rim over which culling fades in
    Importance importance{1, true, 0.0};
    std::string nodeId;
};

}  // namespace mgr
