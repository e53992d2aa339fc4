// The plane value type: made by nodes, read by compositors; small, kept in memory only.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "runtime/engine/value_type.h"
#include "runtime/gl/objects.h"
#include "runtime/model/plane.h"

namespace mgr {

std::string Plane::describe() const
{
    std::ostringstream out;
    out << "plane through (" << point.x << ", " << point.y << ", " << point.z << ") mm, normal (" << normal.x << ", "
        << normal.y << ", " << normal.z << ")";
    return out.str();
}

std::vector<glm::dvec3> planeInBox(const Plane& plane, const Geometry& g)
{
    const glm::dmat4 toWorld = indexToWorld(g);
    const glm::dvec3 last = glm::dvec3(g.size) - 1.0;
    std::vector<glm::dvec3> corners;
    for (int k = 0; k < 8; ++k)
        corners.push_back(glm::dvec3(toWorld * glm::dvec4((k & 1) * last.x, ((k >> 1) & 1) * last.y, ((k >> 2) & 1) * last.z, 1.0)));
    std::vector<glm::dvec3> points;
    for (int a = 0; a < 8; ++a)
        for (int bit = 0; bit < 3; ++bit) {
            const int b = a | (1 << bit);
            if (b == a) continue;  // each edge once: from the corner with the bit clear
            const double da = plane.distance(corners[a]), db = plane.distance(corners[b]);
            if ((da < 0) == (db < 0) && da != 0 && db != 0) continue;
            const double t = da == db ? 0.0 : da / (da - db);
            points.push_back(glm::mix(corners[a], corners[b], t));
        }
    if (points.size() < 3) return points;
    glm::dvec3 centre(0.0);
    for (const auto& p : points) centre += p / static_cast<double>(points.size());
    const PlaneAxes axes = viewAxes(plane);
    auto angle = [&](const glm::dvec3& p) { return std::atan2(glm::dot(p - centre, axes.up), glm::dot(p - centre, axes.right)); };
    std::sort(points.begin(), points.end(), [&](const glm::dvec3& a, const glm::dvec3& b) { return angle(a) < angle(b); });
    return points;
}

PlaneAxes viewAxes(const Plane& plane)
{
    const glm::dvec3 n = glm::abs(plane.normal);
    glm::dvec3 right(1, 0, 0), up(0, 0, 1);
    if (n.z >= n.x && n.z >= n.y) up = {0, -1, 0};              // axial: anterior up
    else if (n.x >= n.y && n.x >= n.z) right = {0, 1, 0};        // sagittal: posterior right
    // Into the plane, right first, then up square to it.
    right = glm::normalize(right - glm::dot(right, plane.normal) * plane.normal);
    up = up - glm::dot(up, plane.normal) * plane.normal - glm::dot(up, right) * right;
    up = glm::length(up) > 1e-9 ? glm::normalize(up) : glm::cross(plane.normal, right);
    return {right, up};
}

namespace {

// A plane as a fragment input: two uniforms of an MgrPlane (shaders/values/plane.glsl), no texture.
class GpuPlane : public GpuData {
public:
    explicit GpuPlane(const Plane& plane) : normal_(plane.normal), point_(plane.point) {}
    void bind(const gl::Program& program, const std::string&, const std::string& info, unsigned) const override
    {
        program.set(info + ".normal", normal_);
        program.set(info + ".point", point_);
    }

private:
    glm::vec3 normal_, point_;
};

const ValueTypeRegistration planeType{ValueTypeDef{
    .type = Plane::kType,
    .doc = "a plane in world mm: a point and a unit normal",
    .madeOn = MadeOn::AnyThread,
    .codec = std::nullopt,
    .exporter = std::nullopt,
    .gpu = GpuBinding{"", "MgrPlane", "values/plane.glsl",
                      [](const PortValue& v) -> std::shared_ptr<const GpuData> { return std::make_shared<GpuPlane>(static_cast<const Plane&>(v)); }},
}};
}  // namespace

}  // namespace mgr
