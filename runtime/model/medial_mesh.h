#pragma once
// A medial model from a mesh that carries per-vertex (u, v, t) and medial positions (the seed's
// BYU surfaces with -uvt and -mpos sidecars, seed L7300-7305; MGR's own medial surfaces): the
// mesh is rasterized in its (u, v) to a grid of spokes, each from the medial position to the
// boundary point (a vertex at t < 1 is carried out along its spoke to t = 1), as the seed's
// mgrView built its U2X maps by drawing the surface in (u, v) (L4030-4052).
#include <string>

#include "runtime/model/medial.h"

namespace mgr {

struct MeshGrid {
    int rows = 24;    // rows along u, at u = i / (rows - 1)
    int around = 32;  // spokes around v, at v = k / around
};

// Throws std::invalid_argument naming what the mesh lacks or leaves uncovered.
MedialModel medialFromMesh(const Mesh& mesh, MedialKind kind, const MeshGrid& grid);

}  // namespace mgr
