// image.structure_set: an RT Structure Set's ROIs filled into a label map on a reference grid.
#include <algorithm>

#include "runtime/engine/node_context.h"
#include "runtime/io/rt_structure.h"
#include "runtime/model/contours.h"
#include "runtime/model/volume.h"

namespace mgr {
namespace {

RtStructureSet load(const NodeContext& c)
{
    try {
        return readStructureSet(c.file("file"));
    } catch (const IoError& e) {
        throw c.error("file", e.what());
    }
}

std::string namesOf(const RtStructureSet& set)
{
    std::string names;
    for (const auto& roi : set.rois) names += (names.empty() ? "'" : ", '") + roi.name + "'";
    return names;
}

// The ROIs to fill: those `rois` names, each with closed contours; else every ROI that has some.
std::vector<const RtRoi*> chosen(const NodeContext& c, const RtStructureSet& set)
{
    std::vector<const RtRoi*> out;
    if (!c.has("rois")) {
        for (const auto& roi : set.rois)
            if (!roi.contours.empty()) out.push_back(&roi);
        if (out.empty()) throw c.error("file", "no ROI of the structure set has closed contours (ROIs: " + namesOf(set) + ")");
        return out;
    }
    const Json& names = c.param("rois");
    for (std::size_t i = 0; i < names.size(); ++i) {
        const std::string name = names[i].get<std::string>();
        const RtRoi* roi = set.find(name);
        const std::string at = "rois." + std::to_string(i);
        if (!roi) throw c.error(at, "the structure set has no ROI named '" + name + "' (it has " + namesOf(set) + ")");
        if (roi->contours.empty())
            throw c.error(at, "ROI '" + name + "' has no closed contours" +
                                  (roi->otherContours ? " (only " + std::to_string(roi->otherContours) + " point or open ones)" : std::string()));
        out.push_back(roi);
    }
    return out;
}

void check(NodeContext& c) { chosen(c, load(c)); }

std::vector<Contour> movedContours(const NodeContext& c, const RtRoi& roi, const Geometry& grid)
{
    std::vector<Contour> contours = roi.contours;
    if (const auto motion = c.transform()) {
        for (auto& contour : contours)
            for (auto& p : contour) p = motion->apply(p, grid.centre());
    }
    return contours;
}

ScalarType labelType(const std::vector<const RtRoi*>& rois)
{
    int largest = 0;
    for (const RtRoi* roi : rois) largest = std::max(largest, roi->number);
    return largest <= 255 ? ScalarType::U8 : largest <= 65535 ? ScalarType::U16 : ScalarType::I32;
}

Outputs evaluate(NodeContext& c)
{
    const RtStructureSet set = load(c);
    const std::vector<const RtRoi*> rois = chosen(c, set);
    for (const RtRoi* roi : rois)
        if (roi->number < 1) throw c.error("file", "ROI '" + roi->name + "' has number " + std::to_string(roi->number) + ": label values start at 1");
    const Geometry& grid = c.inputAs<Volume>("reference").geometry;
    // Each ROI's voxels; painted largest first, so that the smaller wins where they overlap.
    std::vector<std::pair<const RtRoi*, std::vector<std::size_t>>> filled;
    for (const RtRoi* roi : rois) {
        std::vector<std::size_t> voxels;
        try {
            fillContours(movedContours(c, *roi, grid), grid, [&](std::size_t v) { voxels.push_back(v); });
        } catch (const ContourError& e) {
            throw c.error("reference", "ROI '" + roi->name + "': " + e.what());
        }
        filled.emplace_back(roi, std::move(voxels));
    }
    if (std::all_of(filled.begin(), filled.end(), [](const auto& f) { return f.second.empty(); }))
        throw c.error("reference", "no contour of the structure set falls on the grid of '" + c.text("reference") +
                                       "': is it the image the structures were drawn on?");
    std::stable_sort(filled.begin(), filled.end(), [](const auto& a, const auto& b) { return a.second.size() > b.second.size(); });
    auto labels = std::make_shared<Labels>();
    static_cast<Volume&>(*labels) = Volume::allocate(grid, labelType(rois));
    for (const auto& [roi, voxels] : filled)
        for (std::size_t v : voxels) labels->set(v, 0, roi->number);
    for (const RtRoi* roi : rois)
        labels->table.entries.push_back({roi->number, roi->name, glm::vec4(roi->color.value_or(glm::vec3(paletteColor(roi->number))), 1.0f), std::nullopt});
    std::sort(labels->table.entries.begin(), labels->table.entries.end(), [](const auto& a, const auto& b) { return a.value < b.value; });
    labels->computeRange();
    return {{"labels", labels}};
}

const NodeRegistration registration{NodeTypeDef{
    .name = "image.structure_set",
    .doc = "A DICOM RT Structure Set's ROIs filled into a label map on a reference grid, with ROI names and colours.",
    .inputs = {{"reference", {Volume::kType, Labels::kType}, Arity::One}},
    .outputs = {{"labels", Labels::kType, "the ROI Number of the ROI each voxel lies in (the smallest where they overlap), with names and colours"}},
    .fileParams = {"file"},
    .cache = CachePolicy::Memory,
    .check = check,
    .evaluate = evaluate,
}};

}  // namespace
}  // namespace mgr
