// shape.medial: a discrete medial model, fitted to a label or read from a Pablo .m3d file.
#include <cstdio>

#include "nodes/shape/fit_quality.h"
#include "nodes/shape/m3d.h"
#include "nodes/shape/medial_fit.h"
#include "runtime/engine/node_context.h"

namespace mgr {
namespace {

MedialModel fitted(NodeContext& c)
{
    const auto& labels = c.inputAs<Labels>("fit.labels");
    const LabelField field(labels, c.integer("fit.label"));
    FitRequest request;
    request.kind = c.text("fit.kind") == "tube" ? MedialKind::Tube : MedialKind::Slab;
    const Json& grid = c.param("fit.grid");
    request.rows = grid[0].get<int>();
    request.columns = grid[1].get<int>();
    request.spokes = c.integer("fit.spokes");
    if (request.rows < 3) throw c.error("fit.grid", "a model needs at least 3 rows of atoms (the two ends and one between)");
    if (request.kind == MedialKind::Slab && request.columns < 2)
        throw c.error("fit.grid", "a slab needs at least 2 atoms across; a tube is [n, 1] with kind: tube");
    if (request.kind == MedialKind::Tube && request.columns != 1) throw c.error("fit.grid", "a tube's grid is [n, 1]");
    MedialModel model;
    try {
        model = fitMedial(field, request);
    } catch (const IoError& e) {
        throw c.error("fit.label", e.what());
    }
    model.quality = measureQuality(model, labels, field.value());
    if (const LabelEntry* e = labels.table.find(field.value())) model.name = e->name;
    return model;
}

Outputs evaluate(NodeContext& c)
{
    auto model = std::make_shared<MedialModel>();
    if (c.has("fit")) {
        *model = fitted(c);
    } else {
        try {
            *model = readM3d(c.file("file"));
        } catch (const IoError& e) {
            throw c.error("file", e.what());
        }
    }
    if (model->name.empty()) model->name = c.id();
    auto surface = std::make_shared<Mesh>(model->surface(static_cast<float>(c.number("t")), c.integer("density")));
    return {{"medial", model}, {"surface", surface}};
}

const NodeRegistration registration{NodeTypeDef{
    .name = "shape.medial",
    .doc = "A discrete medial model (slab or tube) fitted to a label or read from .m3d.",
    .inputs = {{"fit.labels", {Labels::kType}, Arity::Optional}},
    .outputs = {{"medial", MedialModel::kType, "the model: rows of spokes in (u, v, t)"},
                {"surface", Mesh::kType, "the surface at t, with (u, v, t) and medial positions"}},
    .fileParams = {"file"},
    .cache = CachePolicy::Memory,
    .check = {},
    .evaluate = evaluate,
}};

}  // namespace
}  // namespace mgr
