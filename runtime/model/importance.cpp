#include "runtime/model/importance.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "runtime/model/mesh.h"

namespace mgr {

glm::dvec3 importanceSource(const glm::dvec3& centre, const glm::dvec3& eye, double zoom)
{
    const glm::dvec3 reflected = 2.0 * centre - eye;
    return glm::mix(reflected, centre, zoom);
}

Sphere boundingSphere(const Mesh& mesh)
{
    // The centroid of the solid: signed tetrahedra from the origin, one per face.
    glm::dvec3 weighted(0.0);
    double volume = 0.0;
    for (const auto& t : mesh.triangles) {
        const glm::dvec3 a(mesh.positions[t.x]), b(mesh.positions[t.y]), c(mesh.positions[t.z]);
        const double v = glm::dot(a, glm::cross(b, c)) / 6.0;
        volume += v;
        weighted += v * (a + b + c) / 4.0;
    }
    Sphere s;
    if (std::abs(volume) > 1e-9) {
        s.centre = weighted / volume;
    } else {
        for (const auto& p : mesh.positions) s.centre += glm::dvec3(p) / static_cast<double>(mesh.positions.size());
    }
    for (const auto& p : mesh.positions) s.radius = std::max(s.radius, glm::length(glm::dvec3(p) - s.centre));
    return s;
}

glm::dmat4 shadowViewProjection(const glm::dvec3& source, const Sphere& bound)
{
    const glm::dvec3 toCentre = bound.centre - source;
    const double d = glm::length(toCentre);
    const double radius = std::max(bound.radius, 1e-6) * 1.02;  // a margin: the silhouette's texels inside the map
    const double halfAngle = std::asin(std::min(radius / std::max(d, 1e-9), 0.999));
    const glm::dvec3 forward = toCentre / std::max(d, 1e-12);
    const glm::dvec3 up = std::abs(forward.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
    const double nearPlane = std::max(d - radius, 1e-3 * d) * 0.5, farPlane = (d + radius) * 2.0;
    return glm::perspective(2.0 * halfAngle, 1.0, nearPlane, farPlane) * glm::lookAt(source, bound.centre, up);
}

SphereShadow sphereShadow(const glm::dvec3& source, const Sphere& sphere, const glm::dvec3& x)
{
    SphereShadow out;
    const double length = glm::length(x - source);
    if (length <= 0.0) return out;
    const glm::dvec3 w = (x - source) / length;
    const glm::dvec3 toCentre = sphere.centre - source;
    const double along = glm::dot(toCentre, w);
    out.offAxis = std::sqrt(std::max(glm::dot(toCentre, toCentre) - along * along, 0.0));
    if (out.offAxis >= sphere.radius || along <= 0.0) return out;
    const double half = std::sqrt(sphere.radius * sphere.radius - out.offAxis * out.offAxis);
    out.crosses = true;
    out.behindNear = length - (along - half);
    out.behindFar = length - (along + half);
    return out;
}

std::string Flashlight::describe() const
{
    std::ostringstream out;
    out << "flashlight at (" << centre.x << ", " << centre.y << ", " << centre.z << ") mm, radius " << radius << " mm";
    return out.str();
}

}  // namespace mgr
