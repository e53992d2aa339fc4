// image.segment: threshold -> open -> close -> connected component, through ITK.
#include <itkBinaryThresholdImageFilter.h>
#include <itkConnectedComponentImageFilter.h>
#include <itkImage.h>
#include <itkRelabelComponentImageFilter.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "runtime/io/itk_image.h"
#include "runtime/model/distance_map.h"
#include "runtime/engine/node_context.h"
#include "runtime/model/volume.h"

namespace mgr {
namespace {

using FloatImage = itk::Image<float, 3>;
using MaskImage = itk::Image<std::uint8_t, 3>;
using ComponentImage = itk::Image<std::uint32_t, 3>;
constexpr std::uint8_t kInside = 1;

// Morphology with a ball, through exact Euclidean distance maps, in time linear in the voxels
// whatever the radius (a ball filter's time grows with the ball's volume). The ball is the one
// ITK's BinaryBallStructuringElement would be: R_a = max(1, round(r / spacing_a)) voxels on axis
// a, holding the offsets o with sum (o_a / (R_a + 0.5))^2 <= 1. Measuring distance in steps of
// 1 / (R_a + 0.5) turns that ellipsoid into the unit ball.
glm::dvec3 ballStep(const Volume& v, double radiusMm)
{
    glm::dvec3 step;
    for (int a = 0; a < 3; ++a) step[a] = 1.0 / (std::max(1.0, std::round(radiusMm / v.geometry.spacing[a])) + 0.5);
    return step;
}

// Sets to `to` every voxel within the ball of a voxel whose value is `of`. Erosion (of 0, to 0):
// a voxel stays when no background voxel lies within its ball; outside the grid counts as
// foreground, as ITK's erosion has it. Dilation (of 1, to 1): a voxel is set when a foreground
// voxel lies within its ball.
void setWithinBall(MaskImage& mask, const Volume& v, double radiusMm, std::uint8_t of, std::uint8_t to)
{
    std::uint8_t* m = mask.GetBufferPointer();
    const std::vector<float> d = squaredDistanceMap({m, v.voxelCount()}, v.geometry.size, ballStep(v, radiusMm), of);
    for (std::size_t i = 0; i < d.size(); ++i)
        if (d[i] <= 1.0f) m[i] = to;
}

void erode(MaskImage& mask, const Volume& v, double radiusMm) { setWithinBall(mask, v, radiusMm, 0, 0); }
void dilate(MaskImage& mask, const Volume& v, double radiusMm) { setWithinBall(mask, v, radiusMm, kInside, kInside); }

void opening(MaskImage& mask, const Volume& v, double radiusMm)
{
    if (radiusMm <= 0) return;
    erode(mask, v, radiusMm);
    dilate(mask, v, radiusMm);
}

// ITK's closing pads the grid with background first; here beyond the edge stays foreground in
// the erosion, so next to the edge a closing keeps what ITK's keeps and sometimes a little more.
void closing(MaskImage& mask, const Volume& v, double radiusMm)
{
    if (radiusMm <= 0) return;
    dilate(mask, v, radiusMm);
    erode(mask, v, radiusMm);
}

void check(NodeContext& c)
{
    const Json& range = c.param("threshold");
    if (range[0].get<double>() > range[1].get<double>())
        throw c.error("threshold", "low " + range[0].dump() + " is above high " + range[1].dump());
    if (c.has("within.half_space") && !(glm::length(c.vec3("within.half_space.normal")) > 0))
        throw c.error("within.half_space.normal", "a half-space needs a normal that is not zero");
    if (c.has("within.box")) {
        const glm::dvec3 lo = c.vec3("within.box.min"), hi = c.vec3("within.box.max");
        if (lo.x > hi.x || lo.y > hi.y || lo.z > hi.z) throw c.error("within.box", "min is above max on an axis");
    }
}

// Whether voxel centre `world` is in the node's `within` region (everywhere without one).
std::function<bool(const glm::dvec3&)> region(const NodeContext& c)
{
    const bool half = c.has("within.half_space"), box = c.has("within.box");
    const glm::dvec3 point = half ? c.vec3("within.half_space.point") : glm::dvec3(0.0);
    const glm::dvec3 normal = half ? c.vec3("within.half_space.normal") : glm::dvec3(0.0);
    const glm::dvec3 lo = box ? c.vec3("within.box.min") : glm::dvec3(0.0), hi = box ? c.vec3("within.box.max") : glm::dvec3(0.0);
    return [=](const glm::dvec3& x) {
        if (half && glm::dot(x - point, normal) < 0) return false;
        return !box || (glm::all(glm::greaterThanEqual(x, lo)) && glm::all(glm::lessThanEqual(x, hi)));
    };
}

// Clears the mask outside the region, before morphology and components see it.
void restrict(const NodeContext& c, const Volume& v, MaskImage& mask)
{
    if (!c.has("within")) return;
    const auto keep = region(c);
    std::uint8_t* m = mask.GetBufferPointer();
    for (int k = 0; k < v.geometry.size.z; ++k)
        for (int j = 0; j < v.geometry.size.y; ++j)
            for (int i = 0; i < v.geometry.size.x; ++i)
                if (!keep(v.geometry.indexToWorld({i, j, k}))) m[v.index(i, j, k)] = 0;
}

MaskImage::Pointer threshold(const NodeContext& c, const Volume& v)
{
    const Json& range = c.param("threshold");
    const double low = range[0].get<double>(), high = range[1].get<double>();
    auto filter = itk::BinaryThresholdImageFilter<FloatImage, MaskImage>::New();
    filter->SetInput(floatItkImage(v));
    filter->SetLowerThreshold(static_cast<float>(low));
    filter->SetUpperThreshold(static_cast<float>(high));
    filter->SetInsideValue(kInside);
    filter->SetOutsideValue(0);
    filter->Update();
    return filter->GetOutput();
}

// Components sorted by size: 1 is the largest.
ComponentImage::Pointer components(MaskImage::Pointer mask)
{
    auto connected = itk::ConnectedComponentImageFilter<MaskImage, ComponentImage>::New();
    connected->SetInput(mask);
    connected->SetFullyConnected(false);
    auto relabel = itk::RelabelComponentImageFilter<ComponentImage, ComponentImage>::New();
    relabel->SetInput(connected->GetOutput());
    relabel->Update();
    return relabel->GetOutput();
}

std::uint32_t componentAtSeed(const NodeContext& c, const Volume& v, const ComponentImage& labels)
{
    const glm::dvec3 seed = c.vec3("component.seed");
    const glm::dvec3 index = glm::round(v.geometry.worldToIndex(seed));
    std::ostringstream where;
    where << "seed (" << seed.x << ", " << seed.y << ", " << seed.z << ") mm";
    if (!v.containsIndex(index)) throw c.error("component.seed", where.str() + " is outside the source volume");
    const std::uint32_t id = labels.GetBufferPointer()[v.index(static_cast<int>(index.x), static_cast<int>(index.y),
                                                                static_cast<int>(index.z))];
    if (id == 0) throw c.error("component.seed", where.str() + " is not inside the thresholded region");
    return id;
}

// Which voxels survive the component selection, as a predicate on the component id.
std::function<bool(std::uint32_t)> selection(const NodeContext& c, const Volume& v, const ComponentImage* labels)
{
    const Json& component = c.param("component");
    if (component.is_string() && component.get<std::string>() == "all") return [](std::uint32_t id) { return id != 0; };
    if (component.is_string()) return [](std::uint32_t id) { return id == 1; };
    const std::uint32_t keep = componentAtSeed(c, v, *labels);
    return [keep](std::uint32_t id) { return id == keep; };
}

std::shared_ptr<Labels> makeLabels(const NodeContext& c, const Volume& source)
{
    const int value = c.integer("label");
    auto out = std::make_shared<Labels>();
    static_cast<Volume&>(*out) = Volume::allocate(source.geometry, value > 255 ? ScalarType::U16 : ScalarType::U8);
    LabelEntry entry;
    entry.value = value;
    entry.name = c.has("name") ? c.text("name") : c.id();
    entry.color = paletteColor(value);
    if (c.has("color")) {
        const Json& rgb = c.param("color");
        for (std::size_t i = 0; i < rgb.size(); ++i) entry.color[static_cast<int>(i)] = rgb[i].get<float>();
    }
    out->table.entries.push_back(entry);
    return out;
}

Outputs evaluate(NodeContext& c)
{
    check(c);
    const auto& source = c.inputAs<Volume>("source");
    if (source.components != 1) throw c.error("source", "segmentation needs a scalar volume");
    MaskImage::Pointer mask = threshold(c, source);
    restrict(c, source, *mask);
    opening(*mask, source, c.number("open"));
    closing(*mask, source, c.number("close"));
    const bool all = c.param("component") == "all";
    const ComponentImage::Pointer ids = all ? nullptr : components(mask);
    const auto keep = selection(c, source, ids.GetPointer());
    auto out = makeLabels(c, source);
    const std::uint8_t* inside = mask->GetBufferPointer();
    const std::uint32_t* id = ids ? ids->GetBufferPointer() : nullptr;
    const int value = out->table.entries.front().value;
    for (std::size_t i = 0; i < out->voxelCount(); ++i)
        if (inside[i] && keep(id ? id[i] : 1)) out->set(i, 0, value);
    out->computeRange();
    return {{"labels", out}};
}

const NodeRegistration registration{NodeTypeDef{
    .name = "image.segment",
    .doc = "Threshold, morphology and connected components of a volume, producing one label.",
    .inputs = {{"source", {Volume::kType, Labels::kType}, Arity::One}},
    .outputs = {{"labels", Labels::kType, "the segmented label (one value) with its table entry"}},
    .fileParams = {},
    .cache = CachePolicy::Disk,
    .check = check,
    .evaluate = evaluate,
}};

}  // namespace
}  // namespace mgr
