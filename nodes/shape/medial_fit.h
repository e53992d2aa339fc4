#pragma once
// Fitting a medial model to a label, and measuring how well its boundary matches the label.
#include <cstdint>
#include <vector>

#include "runtime/model/medial.h"
#include "runtime/model/volume.h"

namespace mgr {

// The label as a smooth field: the trilinear interpolation of (voxel == value), so its 0.5
// level is the label's surface, halfway between inside and outside voxel centres.
class LabelField {
public:
    LabelField(const Volume& labels, int value);
    float at(const glm::vec3& world) const;
    // Distance from `from` along unit `dir` to where the field drops below 0.5; 0 if `from`
    // is outside. Found by stepping a quarter voxel, then bisection.
    float toBoundary(const glm::vec3& from, const glm::vec3& dir) const;
    const Volume& volume() const { return labels_; }
    int value() const { return value_; }
    float voxel() const { return voxel_; }  // the smallest spacing, mm

private:
    const Volume& labels_;
    int value_;
    float voxel_;
    float reach_;  // no spoke is longer than the grid's diagonal
    // 1 where the voxel has the value, over the label's bounding box grown by one voxel (the
    // field's support), read once instead of through the volume's scalar type at every sample.
    std::vector<std::uint8_t> mask_;
    glm::ivec3 low_{0}, size_{0};
    glm::dmat3 toIndex_{1.0};  // world - origin -> continuous index
};

// 0 in rows, columns or spokes: chosen from the object's size (docs/medial.md: about one row
// every 2 voxels along it, one atom every 2.5 voxels across a slab, one spoke every 1.5
// voxels around a tube).
struct FitRequest {
    MedialKind kind = MedialKind::Slab;
    int rows = 0;     // atoms along u
    int columns = 0;  // slabs: atoms across the sheet
    int spokes = 0;   // tubes: spokes around each atom
    // Fit like this model of the same structure (an atlas's): its ends and first spoke anchor
    // the fit, so that the two models' (u, v, t) correspond (colour transfer). Null: alone.
    const MedialModel* like = nullptr;
};

// Throws IoError when the label is empty or too small to fit.
MedialModel fitMedial(const LabelField& field, const FitRequest& request);

}  // namespace mgr
