// image.labels: a label volume with its label table.
#include <cmath>
#include <sstream>

#include "runtime/base/paths.h"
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

std::optional<int> layerOf(const NodeContext& c)
{
    return c.has("layer") ? std::optional<int>(c.integer("layer")) : std::nullopt;
}

// A volume with one component, or a segmentation's layers.
void checkLayout(const NodeContext& c, const VolumeInfo& info)
{
    if (info.segments.empty() && c.has("layer"))
        throw c.error("layer", "'layer' picks a layer of a 3D Slicer segmentation, and " + quoted(c.file("file")) +
                                   " has no Segment keys");
    if (info.segments.empty() && info.components != 1)
        throw c.error("file", "a label volume has one component, this one has " + std::to_string(info.components));
    for (const auto& s : info.segments)
        if (s.layer >= info.components)
            throw c.error("file", "segment '" + s.name + "' is in layer " + std::to_string(s.layer) + ", and " +
                                      quoted(c.file("file")) + " has " + std::to_string(info.components) +
                                      (info.components == 1 ? " layer" : " layers"));
    if (c.has("layer") && c.integer("layer") >= info.components)
        throw c.error("layer", "layer " + std::to_string(c.integer("layer")) + " asked for; " + quoted(c.file("file")) +
                                   " has " + std::to_string(info.components) + (info.components == 1 ? " layer" : " layers"));
}

void check(NodeContext& c)
{
    try {
        checkLayout(c, readVolumeInfo(c.file("file")));
    } catch (const IoError& e) {
        throw c.error("file", e.what());
    }
    loadTable(c, nullptr);
}

// The file's labels; a segmentation's segments give the names and colours.
void readLabels(NodeContext& c, Labels& labels)
{
    const VolumeInfo info = readVolumeInfo(c.file("file"));
    checkLayout(c, info);
    Volume volume = readVolume(c.file("file"));
    if (info.segments.empty()) {
        static_cast<Volume&>(labels) = std::move(volume);
        return;
    }
    std::vector<std::string> overlaps;
    labels = labelsFromSegments(volume, info.segments, layerOf(c), quoted(c.file("file")), overlaps);
    labels.notes = std::move(overlaps);
}

Outputs evaluate(NodeContext& c)
{
    auto labels = std::make_shared<Labels>();
    try {
        readLabels(c, *labels);
    } catch (const IoError& e) {
        throw c.error("file", e.what());
    }
    makeIntegral(c, *labels);
    if (const auto motion = c.transform()) moveRigidly(*labels, *motion);
    labels->window.reset();
    if (c.has("table") || c.has("lut") || labels->table.entries.empty()) labels->table = loadTable(c, labels.get());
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
