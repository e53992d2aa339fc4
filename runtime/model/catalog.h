#pragma once
// The scene catalog (seed §3.1, L2496-2843): for every point of a grid, which object it belongs
// to and where inside it, as (u, v, t); and per object the u2x maps back to the world.
#include <memory>
#include <string>
#include <vector>

#include "runtime/model/medial.h"
#include "runtime/model/volume.h"

namespace mgr {

struct CatalogObject {
    int id = 0;          // the value in x2u's object channel and in the objects labels
    std::string name;
    MedialKind kind = MedialKind::Slab;
    int u2xColumn = 0;   // its maps are columns [u2xColumn, u2xColumn + u2xSize) of the u2x images
    glm::vec4 color{1.0f};
};

class Catalog : public PortValue {
public:
    // x2u: 4 x uint16 per voxel, (u, q, s) scaled to [0, 65535] and the object id (0: none, where
    // s reads 1: the collar's edge). (q, s) is the seed's split mapping of (v, t), below.
    std::shared_ptr<const Volume> x2u;
    std::shared_ptr<const Labels> objects;       // the object id where t <= 1, with names and colours
    std::shared_ptr<const Image2D> u2xMedial;    // RGBA float: xyz world mm of the medial point at (u, v)
    std::shared_ptr<const Image2D> u2xBoundary;  // ... of the boundary point
    std::vector<CatalogObject> table;
    int u2xSize = 64;

    static constexpr PortType kType{"catalog"};
    PortType type() const override { return kType; }
    std::string describe() const override;
    std::string probe(double x, double y, double z) const override;

    // The catalog at a world point: object, u, v, t; nothing outside every collar.
    struct Sample {
        int object = 0;
        float u = 0, v = 0, t = 0;
    };
    Sample at(const glm::dvec3& world) const;
    // u2x(u, v, t) = mix(medial(u, v), boundary(u, v), t), bilinear in the maps as the GPU reads them.
    glm::vec3 toWorld(int object, float u, float v, float t) const;
};

constexpr float kCatalogScale = 65535.0f;

// The seed's split mapping (Eqn. 6, read as q = 2 - 2v for v > 0.5): q = 2v on the top side
// (v <= 0.5), 2 - 2v on the bottom; s = 0.5 + t/4 on the top, 0.5 - t/4 on the bottom (t/4, not
// the seed's t/2, so the collar up to t = 2 stays in [0, 1]). Across a slab's medial sheet
// both are continuous (top and bottom meet at s = 0.5 with equal q), so interpolating x2u there
// gives the right side's coordinates instead of v = 0.5.
glm::vec2 splitMapping(float v, float t);
// Back to (v, t).
glm::vec2 unsplitMapping(float q, float s);

}  // namespace mgr
