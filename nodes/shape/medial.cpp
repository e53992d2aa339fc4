// shape.medial: a discrete medial model, fitted to a label or read from a Pablo .m3d file.
#include "nodes/shape/fit_quality.h"
#include "nodes/shape/importance.h"
#include "nodes/shape/m3d.h"
#include "nodes/shape/medial_fit.h"
#include "runtime/model/medial_mesh.h"
#include "runtime/engine/node_context.h"

namespace mgr {
namespace {

// The request as the scene writes it; what it leaves out is sized from the object (0).
FitRequest requestOf(const NodeContext& c)
{
    FitRequest request;
    request.kind = c.text("fit.kind") == "tube" ? MedialKind::Tube : MedialKind::Slab;
    if (c.has("fit.grid")) {
        const Json& grid = c.param("fit.grid");
        request.rows = grid[0].get<int>();
        request.columns = grid[1].get<int>();
        if (request.rows < 3) throw c.error("fit.grid", "a model needs at least 3 rows of atoms (the two ends and one between)");
        if (request.kind == MedialKind::Slab && request.columns < 2)
            throw c.error("fit.grid", "a slab needs at least 2 atoms across; a tube is [n, 1] with kind: tube");
        if (request.kind == MedialKind::Tube && request.columns != 1) throw c.error("fit.grid", "a tube's grid is [n, 1]");
    }
    if (c.has("fit.spokes")) {
        if (request.kind == MedialKind::Slab) throw c.error("fit.spokes", "spokes are a tube's; a slab's follow from its grid");
        request.spokes = c.integer("fit.spokes");
    }
    return request;
}

// `mgr validate` finds what a fit would refuse without fitting.
void check(NodeContext& c)
{
    if (c.has("fit")) requestOf(c);
}

MedialModel fitted(NodeContext& c)
{
    const auto& labels = c.inputAs<Labels>("fit.labels");
    const LabelField field(labels, c.integer("fit.label"));
    FitRequest request = requestOf(c);
    if (c.has("fit.like")) {
        const auto& like = c.inputAs<MedialModel>("fit.like");
        if (like.kind != request.kind)
            throw c.error("fit.like", "'" + c.text("fit.like") + "' is a " + medialKindName(like.kind) + ", this fit a " + medialKindName(request.kind) +
                                          ": a fit follows a model of its own kind");
        request.like = &like;
        if (!c.has("fit.grid")) request.rows = like.grid.x, request.columns = like.grid.y;  // the same grid (the seed's L3869)
        if (request.kind == MedialKind::Tube && !c.has("fit.spokes")) request.spokes = like.spokesPerRow();
    }
    MedialModel model;
    try {
        model = fitMedial(field, request);
        model.quality = measureQuality(model, labels, field.value());
    } catch (const IoError& e) {
        throw c.error("fit.label", e.what());
    }
    model.name = labels.table.nameOf(field.value());
    return model;
}

// A model resampled from a mesh with (u, v, t) and medial positions (BYU sidecars).
MedialModel fromMesh(NodeContext& c)
{
    const auto& mesh = c.inputAs<Mesh>("mesh.surface");
    const MedialKind kind = c.text("mesh.kind") == "tube" ? MedialKind::Tube : MedialKind::Slab;
    try {
        return medialFromMesh(mesh, kind, {c.integer("mesh.rows"), c.integer("mesh.spokes")});
    } catch (const std::invalid_argument& e) {
        throw c.error("mesh.surface", "'" + c.text("mesh.surface") + "': " + e.what());
    }
}

Outputs evaluate(NodeContext& c)
{
    auto model = std::make_shared<MedialModel>();
    if (c.has("fit")) {
        *model = fitted(c);
    } else if (c.has("mesh")) {
        *model = fromMesh(c);
    } else {
        try {
            *model = readM3d(c.file("file"));
        } catch (const IoError& e) {
            throw c.error("file", e.what());
        }
    }
    if (model->name.empty()) model->name = c.id();
    auto surface = std::make_shared<Mesh>(model->surface(static_cast<float>(c.number("t")), c.integer("density")));
    readImportance(c, *surface);
    return {{"medial", model}, {"surface", surface}};
}

const NodeRegistration registration{NodeTypeDef{
    .name = "shape.medial",
    .doc = "A discrete medial model (slab or tube) fitted to a label or read from .m3d.",
    .inputs = {{"fit.labels", {Labels::kType}, Arity::Optional}, {"fit.like", {MedialModel::kType}, Arity::Optional},
               {"mesh.surface", {Mesh::kType}, Arity::Optional}},
    .outputs = {{"medial", MedialModel::kType, "the model: rows of spokes in (u, v, t)"},
                {"surface", Mesh::kType, "the surface at t, with (u, v, t) and medial positions"}},
    .fileParams = {"file"},
    .cache = CachePolicy::Disk,  // fits take a few hundred milliseconds each
    .check = check,
    .evaluate = evaluate,
}};

}  // namespace
}  // namespace mgr
