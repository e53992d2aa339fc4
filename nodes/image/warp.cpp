// image.warp: a volume and/or its labels resampled through a displacement field, by ITK's
// WarpImageFilter: the warped image at x is the source at x + d(x) (the pull convention the
// warp fragments use), trilinear for the volume, nearest for the labels. A deformed "patient"
// made from an atlas by a known field is what the colour transfer's accuracy is measured on
// (docs/appearance.md).
#include <itkLinearInterpolateImageFunction.h>
#include <itkNearestNeighborInterpolateImageFunction.h>
#include <itkVector.h>
#include <itkWarpImageFilter.h>

#include <algorithm>
#include <cmath>

#include "runtime/engine/node_context.h"
#include "runtime/io/itk_image.h"
#include "runtime/model/volume.h"

namespace mgr {
namespace {

using FloatImage = itk::Image<float, 3>;
using VectorImage = itk::Image<itk::Vector<float, 3>, 3>;

VectorImage::Pointer toItk(const Field& f)
{
    auto image = makeItkImage<VectorImage>(f.geometry);
    auto* out = image->GetBufferPointer();
    const std::vector<float> d = f.floats();  // 3 components a voxel
    for (std::size_t i = 0; i < f.voxelCount(); ++i)
        for (unsigned k = 0; k < 3; ++k) out[i][k] = d[3 * i + k];
    return image;
}

// The source on its own grid at x + d(x); outside the source, `padding`. Values are rounded
// and clamped to the source's scalar type (labels come out as they went in: nearest).
template <class Interpolator> void warpInto(const Volume& source, const Field& field, double padding, Volume& out)
{
    using Warp = itk::WarpImageFilter<FloatImage, FloatImage, VectorImage>;
    auto warp = Warp::New();
    const auto input = floatItkImage(source);
    warp->SetInput(input);
    warp->SetDisplacementField(toItk(field));
    warp->SetInterpolator(Interpolator::New());
    warp->SetOutputParametersFromImage(input);
    warp->SetEdgePaddingValue(static_cast<float>(padding));
    warp->Update();
    const float* values = warp->GetOutput()->GetBufferPointer();
    const bool integer = source.scalar != ScalarType::F32 && source.scalar != ScalarType::F64;
    for (std::size_t i = 0; i < out.voxelCount(); ++i) out.set(i, 0, integer ? std::round(values[i]) : values[i]);
}

void check(NodeContext& c)
{
    if (!c.has("volume") && !c.has("labels")) throw c.error("field", "give a 'volume' or 'labels' (or both) to warp");
}

Outputs evaluate(NodeContext& c)
{
    check(c);
    const auto& field = c.inputAs<Field>("field");
    Outputs out;
    if (c.has("volume")) {
        const auto& source = c.inputAs<Volume>("volume");
        if (source.components != 1)
            throw c.error("volume", "warping a " + std::to_string(source.components) + "-component volume (MGR warps scalar volumes)");
        auto warped = std::make_shared<Volume>(Volume::allocate(source.geometry, source.scalar));
        warped->units = source.units;
        warped->window = source.window;
        const double padding = source.range.empty() ? 0.0 : source.range[0].min;  // air for a CT
        warpInto<itk::LinearInterpolateImageFunction<FloatImage, double>>(source, field, padding, *warped);
        warped->computeRange();
        out["volume"] = warped;
    }
    if (c.has("labels")) {
        const auto& source = c.inputAs<Labels>("labels");
        auto warped = std::make_shared<Labels>();
        static_cast<Volume&>(*warped) = Volume::allocate(source.geometry, source.scalar);
        warped->table = source.table;
        warpInto<itk::NearestNeighborInterpolateImageFunction<FloatImage, double>>(source, field, 0.0, *warped);
        warped->computeRange();
        out["labels"] = warped;
    }
    return out;
}

const NodeRegistration registration{NodeTypeDef{
    .name = "image.warp",
    .doc = "A volume and/or labels resampled through a displacement field (pull: the result at x is the source at x + d(x)), by ITK.",
    .inputs = {{"volume", {Volume::kType}, Arity::Optional}, {"labels", {Labels::kType}, Arity::Optional}, {"field", {Field::kType}, Arity::One}},
    .outputs = {{"volume", Volume::kType, "the volume warped, trilinear, on its own grid"},
                {"labels", Labels::kType, "the labels warped, nearest, on their own grid, with their table"}},
    .fileParams = {},
    .cache = CachePolicy::Disk,
    .check = check,
    .evaluate = evaluate,
}};

}  // namespace
}  // namespace mgr
