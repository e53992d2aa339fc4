// image.labels: a label volume with its label table.
#include <cmath>
#include <sstream>

#include "runtime/io/label_table.h"
#include "runtime/io/volume_io.h"
#include "runtime/engine/node_context.h"
#include "runtime/model/volume.h"

namespace mgr {
namespace {

// Float files that hold whole numbers are accepted and stored as int32; anything else is not
// a label volume.
void makeIntegral(const NodeContext& c, Volume& v)
{
    if (v.components != 1) throw c.error("file", "a label volume has one component, this one has " +
                                                     std::to_string(v.components));
    if (isIntegral(v.scalar)) return;
    Volume converted = Volume::allocate(v.geometry, ScalarType::I32);
    for (std::size_t i = 0; i < v.voxelCount(); ++i) {
        const double x = v.at(i);
        if (x != std::round(x)) {
            std::ostringstream text;
            text << "holds non-integer value " << x << ": not a label volume";
            throw c.error("file", text.str());
        }
        converted.set(i, 0, x);
    }
    converted.range = v.range;
    v.data = std::move(converted.data);
    v.scalar = ScalarType::I32;
}

// The table, coloured by the lut when there is one. Without a table, a lut colours the
// values present in `labels` (named by their value): tables are optional.
LabelTable loadTable(const NodeContext& c, const Labels* labels)
{
    LabelTable table;
    try {
        if (c.has("table")) table = readLabelTable(c.file("table"));
        if (c.has("lut")) {
            const ColorLut lut = readColorLut(c.file("lut"));
            if (!c.has("table") && labels)
                for (const auto& [value, count] : labels->histogram())
                    if (value != 0) table.entries.push_back({value, labels->table.nameOf(value), paletteColor(value), std::nullopt});
            applyLut(table, lut);
        }
    } catch (const IoError& e) {
        throw c.error(c.has("lut") ? "lut" : "table", e.what());
    }
    return table;
}

void check(NodeContext& c)
{
    try {
        const VolumeInfo info = readVolumeInfo(c.file("file"));
        if (info.components != 1) throw c.error("file", "a label volume has one component");
    } catch (const IoError& e) {
        throw c.error("file", e.what());
    }
    loadTable(c, nullptr);
}

Outputs evaluate(NodeContext& c)
{
    auto labels = std::make_shared<Labels>();
    try {
        static_cast<Volume&>(*labels) = readVolume(c.file("file"));
    } catch (const IoError& e) {
        throw c.error("file", e.what());
    }
    makeIntegral(c, *labels);
    if (const auto motion = c.transform()) moveRigidly(*labels, *motion);
    labels->window.reset();
    labels->table = loadTable(c, labels.get());
    return {{"labels", labels}};
}

const NodeRegistration registration{NodeTypeDef{
    .name = "image.labels",
    .doc = "An integer label volume with names and colors.",
    .inputs = {},
    .outputs = {{"labels", Labels::kType, "label values with their table"}},
    .fileParams = {"file", "table", "lut"},
    .cache = CachePolicy::Memory,
    .check = check,
    .evaluate = evaluate,
}};

}  // namespace
}  // namespace mgr
