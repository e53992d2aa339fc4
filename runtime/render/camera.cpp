#include "runtime/render/camera.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace mgr {

namespace {

// The orbit's eye: (0, -1, 0) turned by the azimuth about +z, then raised by the elevation.
glm::dvec3 orbitEye(const Camera& camera, glm::dvec3 target, double distance)
{
    const double az = glm::radians(camera.azimuth);
    const double el = glm::radians(std::clamp(camera.elevation, -89.9, 89.9));
    const glm::dvec3 toEye{std::cos(el) * std::sin(az), -std::cos(el) * std::cos(az), std::sin(el)};
    return target + distance * toEye;
}

// The whole bounding sphere fits the vertical field of view, with a 5 % margin.
double framingDistance(const Camera& camera, const Bounds& bounds)
{
    return camera.distance.value_or(bounds.radius / std::sin(glm::radians(camera.fov) / 2.0) * 1.05);
}

}  // namespace

std::optional<ViewPose> makePose(glm::dvec3 position, glm::dvec3 direction, glm::dvec3 up)
{
    const double length = glm::length(direction);
    if (!(length > 0) || !std::isfinite(length)) return std::nullopt;
    const glm::dvec3 forward = direction / length;
    const glm::dvec3 square = up - glm::dot(up, forward) * forward;
    if (!(glm::length(square) > 1e-9 * std::max(1.0, glm::length(up)))) return std::nullopt;
    return ViewPose{position, forward, glm::normalize(square)};
}

ViewPose poseOf(const Camera& camera, const Bounds& bounds)
{
    if (camera.pose) return *camera.pose;
    const glm::dvec3 target = camera.target.value_or(bounds.center);
    const glm::dvec3 eye = orbitEye(camera, target, framingDistance(camera, bounds));
    // Elevation is clamped below 90 degrees, so the view is never along +z.
    return *makePose(eye, target - eye, {0, 0, 1});
}

View makeView(const Camera& camera, const Bounds& bounds, glm::ivec2 size)
{
    const double halfFov = glm::radians(camera.fov) / 2.0;
    View v;
    double distance = 0;    // eye to target
    double farPlane = 0;
    if (camera.pose) {
        const ViewPose& p = *camera.pose;
        v.eye = p.position;
        // The point ahead nearest the bounds' centre (at least 1 mm ahead): what the viewer pans at.
        distance = std::max(1.0, glm::dot(bounds.center - p.position, p.forward));
        v.target = p.position + distance * p.forward;
        v.view = glm::lookAt(v.eye, v.target, p.up);
        farPlane = glm::length(bounds.center - p.position) + 1.05 * bounds.radius + 1.0;
    } else {
        v.target = camera.target.value_or(bounds.center);
        distance = framingDistance(camera, bounds);
        v.eye = orbitEye(camera, v.target, distance);
        v.view = glm::lookAt(v.eye, v.target, glm::dvec3(0, 0, 1));
        farPlane = distance + 2.0 * bounds.radius;
    }
    const double aspect = static_cast<double>(size.x) / std::max(1, size.y);
    // A near plane close to the eye: the camera may be inside the volume (endoscopy).
    const double nearPlane = std::max(0.1, std::min(1.0, farPlane * 1e-4));
    if (camera.projection == Projection::Orthographic) {
        const double h = distance * std::tan(halfFov);
        v.projection = glm::ortho(-h * aspect, h * aspect, -h, h, nearPlane, farPlane);
    } else {
        v.projection = glm::perspective(2.0 * halfFov, aspect, nearPlane, farPlane);
    }
    return v;
}

Camera orbitOf(const Camera& camera, const Bounds& bounds)
{
    if (!camera.pose) return camera;
    const View v = makeView(camera, bounds, {1, 1});
    const glm::dvec3 toEye = glm::normalize(v.eye - v.target);
    Camera orbit = camera;
    orbit.pose.reset();
    orbit.target = v.target;
    orbit.distance = glm::length(v.eye - v.target);
    orbit.elevation = glm::degrees(std::asin(std::clamp(toEye.z, -1.0, 1.0)));
    // toEye = (cos el sin az, -cos el cos az, sin el)
    orbit.azimuth = glm::degrees(std::atan2(toEye.x, -toEye.y));
    return orbit;
}

}  // namespace mgr
