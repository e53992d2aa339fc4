#include "runtime/model/camera.h"

#include <cmath>

namespace mgr {

namespace {

constexpr double kTwoPi = 6.283185307179586;

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// A unit vector, or a CameraError at `field` when it has no direction.
glm::dvec3 unit(const glm::dvec3& v, const std::string& field, const std::string& what)
{
    const double length = glm::length(v);
    if (!finite(v) || !(length > 1e-9)) throw CameraError{field, what + " must be a finite, non-zero direction"};
    return v / length;
}

void checkSize(glm::ivec2 size)
{
    if (size.x < 1 || size.y < 1) throw CameraError{"size", "the photo size must be at least 1 x 1 pixels"};
}

// The camera's 4 x 4 from its pixel rows: (p w, q w, 0, w) with p = (x + 0.5) / width, where
// x = row0 . X / w (the calibrated pixel, centres at integers).
glm::dmat4 normalised(const ProjectionRows& rows, glm::ivec2 size)
{
    glm::dmat4 m(0.0);  // glm: m[column][row]
    for (int c = 0; c < 4; ++c) {
        m[c][0] = (rows[0][c] + 0.5 * rows[2][c]) / size.x;
        m[c][1] = (rows[1][c] + 0.5 * rows[2][c]) / size.y;
        m[c][3] = rows[2][c];
    }
    return m;
}

}  // namespace

glm::dvec2 PhotoCamera::project(const glm::dvec3& world) const
{
    if (kind == CameraKind::Planar) {
        const glm::dvec4 h = photoFromWorld * glm::dvec4(world, 1.0);
        return glm::dvec2(h.x, h.y) / h.w;
    }
    // Eqn 7 with Program 12's branch, as atan2: theta in [0, 2 pi) from the reference, turning
    // toward axis x reference; on the axis (rho = 0) theta is taken as 0.
    const CylinderMap& m = cylinder;
    const glm::dvec3 d = world - m.origin;
    const double x = glm::dot(d, m.reference), y = glm::dot(d, glm::cross(m.axis, m.reference));
    double theta = std::hypot(x, y) > 1e-9 ? std::atan2(y, x) : 0.0;
    if (theta < 0) theta += kTwoPi;
    const double p = theta / kTwoPi + m.phi;
    // The axis origin is the photo's middle row; up the axis is toward its top.
    return {p - std::floor(p), 0.5 - m.kappa * glm::dot(d, m.axis)};
}

bool PhotoCamera::sees(const glm::dvec3& world) const
{
    if (kind == CameraKind::Planar && (photoFromWorld * glm::dvec4(world, 1.0)).w <= 0) return false;
    const glm::dvec2 pq = project(world);
    return pq.x >= 0 && pq.x <= 1 && pq.y >= 0 && pq.y <= 1;
}

glm::dvec3 PhotoCamera::facing(const glm::dvec3& world) const
{
    if (kind == CameraKind::Planar) return -forward;
    glm::dvec3 radial = world - cylinder.origin;
    radial -= glm::dot(radial, cylinder.axis) * cylinder.axis;
    const double rho = glm::length(radial);
    return rho > 1e-9 ? radial / rho : glm::dvec3(0.0);
}

PhotoCamera planarCamera(const Intrinsics& k, const Pose& pose)
{
    // A negative focal length would be a mirrored camera looking backwards: refused with zero.
    if (!(k.focal.x > 0) || !(k.focal.y > 0) || !std::isfinite(k.focal.x) || !std::isfinite(k.focal.y))
        throw CameraError{"focal", "the focal lengths must be positive (zero makes the camera singular)"};
    if (!std::isfinite(k.centre.x) || !std::isfinite(k.centre.y) || !std::isfinite(k.skew))
        throw CameraError{"centre", "the principal point and skew must be finite"};
    checkSize(k.size);
    if (!finite(pose.position) || !finite(pose.lookAt)) throw CameraError{"position", "the camera's position and look_at must be finite"};
    const glm::dvec3 forward = unit(pose.lookAt - pose.position, "look_at", "look_at - position");
    const glm::dvec3 up = unit(pose.up, "up", "up");
    if (glm::length(glm::cross(forward, up)) < 1e-6) throw CameraError{"up", "up is parallel to the view direction: the camera has no roll"};
    // The camera frame as calibration toolboxes have it: x right, y down the photo, z forward.
    const glm::dvec3 right = glm::normalize(glm::cross(forward, up)), down = glm::cross(forward, right);
    const glm::dmat3 kMatrix(k.focal.x, 0, 0, k.skew, k.focal.y, 0, k.centre.x, k.centre.y, 1);  // columns
    ProjectionRows rows;
    const glm::dvec3 axes[3] = {right, down, forward};
    for (int r = 0; r < 3; ++r) {
        // Row r of K [R | t], t = -R C.
        glm::dvec4 row(0.0);
        for (int a = 0; a < 3; ++a) row += kMatrix[a][r] * glm::dvec4(axes[a], -glm::dot(axes[a], pose.position));
        rows[r] = row;
    }
    return planarCamera(rows, k.size);
}

PhotoCamera planarCamera(const ProjectionRows& rows, glm::ivec2 size)
{
    checkSize(size);
    for (const auto& row : rows)
        if (!std::isfinite(row.x) || !std::isfinite(row.y) || !std::isfinite(row.z) || !std::isfinite(row.w))
            throw CameraError{"matrix", "the projection matrix must be finite"};
    // M, the left 3 x 3 (glm columns hold its columns): singular M is no camera.
    const glm::dmat3 m(rows[0].x, rows[1].x, rows[2].x, rows[0].y, rows[1].y, rows[2].y, rows[0].z, rows[1].z, rows[2].z);
    // Singular relative to the rows' lengths, so that units (pixels, mm) do not matter.
    const double rowLengths = glm::length(glm::dvec3(rows[0])) * glm::length(glm::dvec3(rows[1])) * glm::length(glm::dvec3(rows[2]));
    const double det = glm::determinant(m);
    if (!(rowLengths > 0) || !(std::abs(det) > 1e-9 * rowLengths)) throw CameraError{"matrix", "the left 3 x 3 of the projection matrix is singular"};
    // P and -P are the same camera; the sign with det M > 0 puts w > 0 in front (Hartley and
    // Zisserman: the principal axis is det(M) m3).
    const double sign = det > 0 ? 1.0 : -1.0;
    ProjectionRows p = rows;
    for (auto& row : p) row *= sign;
    PhotoCamera c;
    c.kind = CameraKind::Planar;
    c.photoSize = size;
    c.photoFromWorld = normalised(p, size);
    c.forward = glm::normalize(glm::dvec3(p[2]));
    c.centre = -glm::inverse(sign * m) * glm::dvec3(p[0].w, p[1].w, p[2].w);
    return c;
}

PhotoCamera cylinderCamera(CylinderMap map)
{
    if (!finite(map.origin)) throw CameraError{"origin", "the axis origin must be finite"};
    map.axis = unit(map.axis, "axis", "the axis");
    glm::dvec3 reference = unit(map.reference, "reference", "the reference direction");
    reference -= glm::dot(reference, map.axis) * map.axis;  // into the plane square to the axis
    if (glm::length(reference) < 1e-6) throw CameraError{"reference", "the reference direction is parallel to the axis"};
    map.reference = glm::normalize(reference);
    if (!std::isfinite(map.kappa) || !(map.kappa > 0)) throw CameraError{"kappa", "the stretch kappa must be positive"};
    if (!std::isfinite(map.phi)) throw CameraError{"phi", "the rotation phi must be finite"};
    PhotoCamera c;
    c.kind = CameraKind::Cylinder;
    c.cylinder = map;
    return c;
}

}  // namespace mgr
