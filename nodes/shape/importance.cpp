#include "nodes/shape/importance.h"

#include "runtime/io/mesh_io.h"

namespace mgr {

void readImportance(const NodeContext& c, Mesh& mesh)
{
    if (!c.has("importance")) return;
    if (!isClosed(mesh))
        throw c.error("importance", "an important shape must be closed: this surface has edges with one triangle (or three or more); "
                                    "close it ('close_holes: true' on a mesh file) or make another shape important");
    mesh.importance = Importance{c.integer("importance.rank"), c.text("importance.interior") == "keep", c.number("importance.zoom")};
}

}  // namespace mgr
