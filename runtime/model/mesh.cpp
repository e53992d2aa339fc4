#include "runtime/model/mesh.h"

#include <limits>
#include <sstream>

namespace mgr {

std::string Mesh::describe() const
{
    std::ostringstream out;
    out << positions.size() << " vertices, " << triangles.size() << " triangles";
    if (!uvt.empty()) out << ", (u, v, t)";
    if (!medial.empty()) out << ", medial positions";
    return out.str();
}

void Mesh::computeNormals()
{
    normals.assign(positions.size(), glm::vec3(0.0f));
    for (const auto& t : triangles) {
        // The cross product's length is twice the area: larger faces weigh more.
        const glm::vec3 n = glm::cross(positions[t.y] - positions[t.x], positions[t.z] - positions[t.x]);
        for (int k = 0; k < 3; ++k) normals[t[k]] += n;
    }
    for (auto& n : normals) {
        const float l = glm::length(n);
        n = l > 0.0f ? n / l : glm::vec3(0, 0, 1);
    }
}

void Mesh::normalsFromSpokes()
{
    if (medial.size() != positions.size()) return computeNormals();
    normals.resize(positions.size());
    for (size_t i = 0; i < positions.size(); ++i) {
        const glm::vec3 d = positions[i] - medial[i];
        const float l = glm::length(d);
        normals[i] = l > 0.0f ? d / l : glm::vec3(0, 0, 1);
    }
}

glm::vec3 Mesh::boundsMin() const
{
    glm::vec3 lo(std::numeric_limits<float>::max());
    for (const auto& p : positions) lo = glm::min(lo, p);
    return lo;
}

glm::vec3 Mesh::boundsMax() const
{
    glm::vec3 hi(std::numeric_limits<float>::lowest());
    for (const auto& p : positions) hi = glm::max(hi, p);
    return hi;
}

double Mesh::area() const
{
    double a = 0;
    for (const auto& t : triangles)
        a += 0.5 * glm::length(glm::cross(positions[t.y] - positions[t.x], positions[t.z] - positions[t.x]));
    return a;
}

double Mesh::volume() const
{
    const glm::dvec3 o = 0.5 * (glm::dvec3(boundsMin()) + glm::dvec3(boundsMax()));  // near the mesh: fewer digits lost
    double v6 = 0;
    for (const auto& t : triangles)
        v6 += glm::dot(glm::dvec3(positions[t.x]) - o, glm::cross(glm::dvec3(positions[t.y]) - o, glm::dvec3(positions[t.z]) - o));
    return v6 / 6.0;
}

void Mesh::moveRigidly(const RigidMotion& motion)
{
    const glm::dvec3 centre = 0.5 * (glm::dvec3(boundsMin()) + glm::dvec3(boundsMax()));
    const glm::mat3 r(motion.rotation());
    for (auto& p : positions) p = glm::vec3(motion.apply(p, centre));
    for (auto& m : medial) m = glm::vec3(motion.apply(m, centre));
    for (auto& n : normals) n = r * n;
}

}  // namespace mgr
