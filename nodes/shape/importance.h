#pragma once
// A shape node's `importance` block (schemas/common.schema.json#/$defs/importance), read onto
// the mesh it outputs: shape.mesh, shape.medial and shape.onion share it.
#include "runtime/engine/node_context.h"
#include "runtime/model/mesh.h"

namespace mgr {

// Sets mesh.importance from the block when the node has one; a SceneError at the block for a
// mesh that is not closed (its importance shadow would have no inside).
void readImportance(const NodeContext& c, Mesh& mesh);

}  // namespace mgr
