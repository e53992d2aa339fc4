#pragma once
// How well a medial model fits its label and whether its map folds (issue: object coordinates
// that hold on real anatomy). Shared by shape.medial, its tests and the benchmark.
#include <cstdint>
#include <memory>
#include <vector>

#include "runtime/model/box_tree.h"
#include "runtime/model/medial.h"
#include "runtime/model/mesh.h"
#include "runtime/model/volume.h"

namespace mgr {

// The two-sided distance between the model's t = 1 surface and the label's marching-cubes
// surface, the folded share of the boundary and of the map. Throws IoError for an empty label.
FitQuality measureQuality(const MedialModel& model, const Labels& labels, int value);

// Per face of a closed surface: 1 where it crosses another face (parts of the surface passing
// through each other), or, given medial positions, where it is turned toward the medial locus.
// Faces of no area and pairs that share a corner are no defect.
std::vector<std::uint8_t> surfaceDefects(const Mesh& surface);

// The share of a closed surface's area that is folded: the faces surfaceDefects names, and,
// probed on a sample of the others, a face whose outside (a point `epsilon` mm along its
// normal) lies inside the surface by generalized winding number, or whose inside lies outside
// (a pocket turned inside out). 0 for a well-formed surface.
double foldedShare(const Mesh& surface, float epsilon);
// The same with surfaceDefects(surface) already found.
double foldedShare(const Mesh& surface, const std::vector<std::uint8_t>& defects, float epsilon);

// The share of the medial map's samples (each cell of `density`, at t in (0, 1]) whose
// Jacobian det(dx/da, dx/db, dx/dt) has the minority sign: spokes that cross.
double mapFoldShare(const MedialModel& model, int density);
// Per cell of the model's grid (row * spokesPerRow() + spoke, between rows row and row + 1
// and spokes spoke and spoke + 1): 1 where a sample of the map in it has the minority sign or
// a face of its boundary (at `density`) is a surface defect.
std::vector<std::uint8_t> foldedCells(const MedialModel& model, int density);

// The medial locus along u, row by row through the tails of each spoke (a tube's centre line;
// a slab's atoms, one curve per place across the sheet): the longest curve's length (mm) and
// the largest total turning (degrees, the sum of the angles between successive segments). For
// a smooth locus both hold whatever the number of rows; a zigzag's grow with it.
struct CurveMeasure {
    double length = 0;
    double turning = 0;
};
CurveMeasure medialCurves(const MedialModel& model);

// Generalized winding number of a triangle mesh at p (Jacobson et al. 2013): 1 inside a closed
// surface, 0 outside, by summed solid angles (Van Oosterom and Strackee 1983).
double windingNumber(const Mesh& surface, const glm::dvec3& p);

// The same at many points of one mesh. On a closed mesh (every edge run as often each way) the
// winding number is the faces a ray from p crosses outward less those it crosses inward, found
// through a box tree at about log(faces) per point instead of a solid angle per face: the
// median of three rays, so that one through an edge does not miscount. Open meshes sum solid
// angles. The mesh must outlive the query.
class WindingQuery {
public:
    explicit WindingQuery(const Mesh& surface);
    ~WindingQuery();
    double at(const glm::dvec3& p) const;
    bool closed() const { return closed_; }  // counted along rays

private:
    const Mesh& mesh_;
    bool closed_;
    std::vector<Box> boxes_;
    std::unique_ptr<BoxTree> tree_;
    double reach_ = 0;
};

}  // namespace mgr
