// shape.mesh: a triangle surface from a mesh file (OBJ, PLY, STL, OFF, glTF, BYU with the seed's
// sidecars), or the surface of one label by marching cubes (nodes/shape/label_surface.h).
#include <algorithm>

#include "nodes/shape/importance.h"
#include "nodes/shape/label_surface.h"
#include "runtime/io/mesh_io.h"
#include "runtime/model/mesh.h"
#include "runtime/engine/node_context.h"
#include "runtime/base/text.h"
#include "runtime/model/volume.h"

namespace mgr {
namespace {

void check(NodeContext& c)
{
    if (c.has("label") && !c.has("labels"))
        throw c.error("label", "'label' chooses a value of 'labels'; this node reads 'file'");
    if (!c.has("file")) return;
    const std::string ext = meshExtension(c.file("file"));
    const auto& known = meshReadExtensions();
    if (std::find(known.begin(), known.end(), ext) == known.end())
        throw c.error("file", "unsupported mesh format '" + ext + "' (supported: " + join(known, ", ") + ")");
}

std::shared_ptr<Mesh> surfaceOfLabel(const NodeContext& c)
{
    const auto& labels = c.inputAs<Labels>("labels");
    const int value = c.integer("label");
    std::optional<Mesh> surface = labelSurface(labels, value);
    if (!surface) {
        std::vector<std::string> present;
        for (const auto& [v, count] : labels.histogram())
            if (v != 0 && present.size() < 12) present.push_back(std::to_string(v));
        throw c.error("label", "no voxel of '" + c.text("labels") + "' has the value " + std::to_string(value) +
                                   " (present: " + (present.empty() ? "none" : join(present, ", ")) + ")");
    }
    return std::make_shared<Mesh>(std::move(*surface));
}

// The mesh with its holes closed (wound consistently first, so that each lid agrees with its rim).
void closeMesh(const NodeContext& c, Mesh& mesh)
{
    if (isClosed(mesh)) return;
    orientTriangles(mesh);
    closeHoles(mesh);
    if (!isClosed(mesh))
        throw c.error("close_holes", "'" + c.text(c.has("file") ? "file" : "labels") +
                                         "' cannot be closed: some edges are shared by three or more triangles, or its boundary does not form loops");
}

Outputs evaluate(NodeContext& c)
{
    check(c);
    std::shared_ptr<Mesh> mesh;
    try {
        mesh = c.has("labels") ? surfaceOfLabel(c) : std::make_shared<Mesh>(readMesh(c.file("file")));
    } catch (const IoError& e) {
        throw c.error("file", e.what());
    }
    if (c.flag("close_holes")) closeMesh(c, *mesh);
    if (const auto motion = c.transform()) mesh->moveRigidly(*motion);
    readImportance(c, *mesh);
    return {{"mesh", mesh}};
}

const NodeRegistration registration{NodeTypeDef{
    .name = "shape.mesh",
    .doc = "A triangle surface from a mesh file (OBJ, PLY, STL, OFF, glTF, BYU) or from one label by marching cubes.",
    .inputs = {{"labels", {Labels::kType}, Arity::Optional}},
    .outputs = {{"mesh", Mesh::kType, "world positions (mm, LPS), unit normals, and (u, v, t) and medial positions when the file has them"}},
    .fileParams = {"file"},
    .cache = CachePolicy::Memory,
    .check = check,
    .evaluate = evaluate,
}};

}  // namespace
}  // namespace mgr
