#pragma once
// Moving a Volume's geometry into an itk::Image, for the nodes and tools that run ITK filters.
// Header-only and templated, so only the files that already include ITK pay for it.
#include <itkImage.h>

#include "runtime/model/volume.h"

namespace mgr {

// An allocated ITK image with the volume's size, spacing, origin and direction.
template <class Image> typename Image::Pointer makeItkImage(const Geometry& g)
{
    auto image = Image::New();
    typename Image::RegionType region;
    typename Image::SpacingType spacing;
    typename Image::PointType origin;
    typename Image::DirectionType direction;
    for (unsigned a = 0; a < 3; ++a) {
        const int axis = static_cast<int>(a);
        region.SetSize(a, static_cast<itk::SizeValueType>(g.size[axis]));
        spacing[a] = g.spacing[axis];
        origin[a] = g.origin[axis];
        // ITK's direction is row-major with columns as axes; glm's dmat3 is indexed [column][row].
        for (unsigned r = 0; r < 3; ++r) direction[r][a] = g.direction[axis][static_cast<int>(r)];
    }
    image->SetRegions(region);
    image->SetSpacing(spacing);
    image->SetOrigin(origin);
    image->SetDirection(direction);
    image->Allocate();
    return image;
}

// The geometry of an ITK image (the inverse of makeItkImage's).
template <class Image> Geometry geometryOf(const Image& image)
{
    Geometry g;
    const auto size = image.GetLargestPossibleRegion().GetSize();
    for (unsigned a = 0; a < 3; ++a) {
        const int axis = static_cast<int>(a);
        g.size[axis] = static_cast<int>(size[a]);
        g.spacing[axis] = image.GetSpacing()[a];
        g.origin[axis] = image.GetOrigin()[a];
        for (unsigned r = 0; r < 3; ++r) g.direction[axis][static_cast<int>(r)] = image.GetDirection()[r][a];
    }
    return g;
}

// A scalar volume's first component as a float ITK image on its grid.
inline itk::Image<float, 3>::Pointer floatItkImage(const Volume& v)
{
    auto image = makeItkImage<itk::Image<float, 3>>(v.geometry);
    const std::vector<float> values = v.floats();
    float* out = image->GetBufferPointer();
    const std::size_t c = static_cast<std::size_t>(v.components);
    for (std::size_t i = 0; i < v.voxelCount(); ++i) out[i] = values[i * c];
    return image;
}

}  // namespace mgr
