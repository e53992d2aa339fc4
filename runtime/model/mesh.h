#pragma once
// Triangle meshes as they flow between nodes: world positions (mm, LPS), normals, and the
// optional model-guided attributes the seed's surfaces carry: per-vertex object coordinates
// (u, v, t) and the vertex's medial position (the spoke's tail).
#include <glm/glm.hpp>

#include <optional>
#include <string>
#include <vector>

#include "runtime/engine/port.h"
#include "runtime/model/importance.h"
#include "runtime/model/volume.h"

namespace mgr {

class Mesh : public PortValue {
public:
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;      // unit, one per vertex (computeNormals fills them)
    std::vector<glm::uvec3> triangles;   // counter-clockwise seen from outside
    std::vector<glm::vec3> uvt;          // optional: (u, v, t) per vertex, t = 1 on a boundary
    std::vector<glm::vec3> medial;       // optional: the medial point each vertex's spoke starts at
    std::optional<Importance> importance;  // the shape's `importance` block (docs/importance.md)

    static constexpr PortType kType{"mesh"};
    PortType type() const override { return kType; }
    std::string describe() const override;

    // Area-weighted averages of the faces around each vertex.
    void computeNormals();
    // Spoke directions (vertex - medial) where medial positions are known (the seed's fallback).
    void normalsFromSpokes();
    glm::vec3 boundsMin() const;
    glm::vec3 boundsMax() const;
    double area() const;
    // The volume the triangles enclose, signed: positive when a closed surface is wound outward.
    double volume() const;
    // Positions, medial points and normals carried by the motion (own centre: the box's).
    void moveRigidly(const RigidMotion& motion);
};

}  // namespace mgr
