// shape.onion: a medial model's surface at one t, an onion-skin layer.
#include "nodes/shape/importance.h"
#include "runtime/engine/node_context.h"
#include "runtime/model/medial.h"
#include "runtime/model/mesh.h"

namespace mgr {
namespace {

Outputs evaluate(NodeContext& c)
{
    const auto& model = c.inputAs<MedialModel>("medial");
    auto surface = std::make_shared<Mesh>(model.surface(static_cast<float>(c.number("t")), c.integer("density")));
    readImportance(c, *surface);
    return {{"mesh", surface}};
}

const NodeRegistration registration{NodeTypeDef{
    .name = "shape.onion",
    .doc = "A medial model's surface at one t: an onion-skin layer, with (u, v, t) and medial positions.",
    .inputs = {{"medial", {MedialModel::kType}, Arity::One}},
    .outputs = {{"mesh", Mesh::kType, "the surface at t, with (u, v, t) and medial positions"}},
    .fileParams = {},
    .cache = CachePolicy::Memory,
    .check = {},
    .evaluate = evaluate,
}};

}  // namespace
}  // namespace mgr
