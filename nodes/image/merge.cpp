// image.merge: several label maps on one grid as one, so that a scene reads one label volume
// (one texture fetch a sample) where it would chain a rules node per segment.
#include <map>

#include "runtime/engine/node_context.h"
#include "runtime/model/volume.h"

namespace mgr {
namespace {

std::string nameOf(const NodeContext& c, std::size_t k) { return c.param("labels")[k].get<std::string>(); }

Outputs evaluate(NodeContext& c)
{
    const std::size_t count = c.inputCount("labels");
    if (count == 0) throw c.error("labels", "nothing to merge: give one label map or more");
    const auto& first = c.inputAs<Labels>("labels", 0);
    // Every map on the first's grid, and each value from one map only: two maps with one value
    // could not be told apart afterwards.
    std::map<int, std::size_t> owner;
    int largest = 0;
    for (std::size_t k = 0; k < count; ++k) {
        const auto& labels = c.inputAs<Labels>("labels", k);
        if (!labels.geometry.sameGrid(first.geometry))
            throw c.error("labels", "'" + nameOf(c, k) + "' is not on the grid of '" + nameOf(c, 0) + "' (" + labels.geometry.text() +
                                        " against " + first.geometry.text() + ")");
        for (const auto& e : labels.table.entries) {
            const auto [it, fresh] = owner.emplace(e.value, k);
            if (!fresh && it->second != k)
                throw c.error("labels", "label value " + std::to_string(e.value) + " is in both '" + nameOf(c, it->second) + "' and '" +
                                            nameOf(c, k) + "': give the segments different 'label' values");
        }
        if (!labels.range.empty()) largest = std::max(largest, static_cast<int>(labels.range.front().max));
    }
    auto out = std::make_shared<Labels>();
    static_cast<Volume&>(*out) = Volume::allocate(first.geometry, largest > 255 ? ScalarType::U16 : ScalarType::U8);
    for (std::size_t k = 0; k < count; ++k) {  // later maps win where they overlap
        const auto& labels = c.inputAs<Labels>("labels", k);
        for (std::size_t i = 0; i < out->voxelCount(); ++i)
            if (const double v = labels.at(i); v != 0) out->set(i, 0, v);
        for (const auto& e : labels.table.entries) out->table.entries.push_back(e);
    }
    out->computeRange();
    return {{"labels", out}};
}

const NodeRegistration registration{NodeTypeDef{
    .name = "image.merge",
    .doc = "Several label maps on one grid as one: later maps win where they overlap; their tables joined.",
    .inputs = {{"labels", {Labels::kType}, Arity::Many}},
    .outputs = {{"labels", Labels::kType, "the merged label map, every input's values and table entries"}},
    .fileParams = {},
    .cache = CachePolicy::Memory,
    .check = {},
    .evaluate = evaluate,
}};

}  // namespace
}  // namespace mgr
