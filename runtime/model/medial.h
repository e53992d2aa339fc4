#pragma once
// A discrete medial model in MGR's shrink-wrap coordinates (seed §3.1.1, L2602-2701).
//
// Along the object, u runs 0 -> 1 over `rows`; each row is a ring of spokes around its medial
// locus, a point for a tube, a segment (the medial sheet's cross-section) for a slab. Around a
// ring v runs 0 -> 1 with a seam at 0: for a slab v < 0.5 is the top side, v > 0.5 the bottom,
// the crests at v = 0 and v = 0.5. Through the object t runs 0 on the medial locus (a spoke's
// tail), 1 on the boundary (its tip) and 2 one spoke length outside. The first and last rows
// are the object's ends: every spoke there has zero length at the end point, so the end caps
// are at u = 0 and u = 1.
//
// Between samples the model is smooth: Catmull-Rom in u, and around v (periodically) for the
// tips, so a coarse grid of atoms still implies a round boundary; tails go linearly around v.
#include <glm/glm.hpp>

#include <optional>
#include <string>
#include <vector>

#include "runtime/model/mesh.h"

namespace mgr {

enum class MedialKind { Slab, Tube };
const char* medialKindName(MedialKind kind);

struct Spoke {
    glm::vec3 tail{0.0f};  // on the medial locus (t = 0)
    glm::vec3 tip{0.0f};   // on the boundary (t = 1)
};

struct MedialRow {
    float u = 0.0f;
    std::vector<Spoke> spokes;  // in v order; spoke k sits at v = k / spokes.size()
};

// How well a fitted model matches its label, and whether its map folds (docs/medial.md).
struct FitQuality {
    int label = 0;              // the label value fitted
    double voxel = 1.0;         // mm: the label grid's smallest spacing
    double mean = 0, p95 = 0, max = 0;  // voxels: two-sided distance between the model's t = 1 surface and the label's
    double folded = 0;          // share of the boundary's area that faces into the solid or is turned inside out
    double mapFolds = 0;        // share of the map's samples (cells x t in (0, 1]) whose Jacobian has the minority sign
    double dice = 0;            // of the model's inside (t <= 1 at voxel centres) against the label
    double roundTrip = 0;       // share of the model's voxels x with |u2x(x2u(x)) - x| <= 0.5 voxel
    std::string text() const;   // "two-sided mean 0.31, p95 0.92, max 2.1 voxels (0.3 / 0.9 / 2.1 mm), folded 0.0 %"
};

// The tolerances a fit is held to; outside them `mgr info` and the viewer warn.
struct FitTolerance {
    double p95 = 1.5;       // voxels
    double folded = 0.001;  // of the boundary area
    double dice = 0.92;
    double roundTrip = 0.99;
};

class MedialModel : public PortValue {
public:
    MedialKind kind = MedialKind::Slab;
    glm::ivec2 grid{0};  // the atoms it was made from: rows x columns (tubes: columns = 1)
    std::vector<MedialRow> rows;
    std::string name;
    std::string note;  // how it was made, for `mgr info`
    std::optional<FitQuality> quality;  // fitted models: measured against their label

    static constexpr PortType kType{"medial"};
    PortType type() const override { return kType; }
    std::string describe() const override;
    // What falls outside FitTolerance, one sentence each; empty for a good fit.
    std::vector<std::string> problems(const FitTolerance& tolerance = {}) const;
    std::vector<std::string> warnings() const override { return problems(); }

    int spokesPerRow() const { return rows.empty() ? 0 : static_cast<int>(rows.front().spokes.size()); }
    // The medial point, the boundary point and any point of the model, world mm.
    glm::vec3 medial(float u, float v) const;
    glm::vec3 boundary(float u, float v) const;
    glm::vec3 at(float u, float v, float t) const { return glm::mix(medial(u, v), boundary(u, v), t); }

    // The model sampled `density` times between rows and between spokes: the grid the
    // catalog inverts and the meshes are made of. Row-major, (rows - 1) * density + 1 rows of
    // spokesPerRow() * density samples (the ring is closed: sample 0 follows the last).
    struct Dense {
        int rows = 0, around = 0;
        std::vector<float> u, v;
        std::vector<glm::vec3> tails, tips;
        const glm::vec3& tail(int i, int k) const { return tails[static_cast<size_t>(i * around + k)]; }
        const glm::vec3& tip(int i, int k) const { return tips[static_cast<size_t>(i * around + k)]; }
    };
    Dense dense(int density) const;

    // The surface at constant t (1: the boundary; the seed's AddLayer onion skins otherwise),
    // with per-vertex (u, v, t) and medial positions; normals point outward.
    Mesh surface(float t, int density) const;
    static Mesh surface(const Dense& dense, float t);
};

// Catmull-Rom through p1..p2 (p0 and p3 are the neighbours), f in [0, 1].
glm::vec3 catmullRom(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2, const glm::vec3& p3, float f);

}  // namespace mgr
