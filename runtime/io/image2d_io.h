#pragma once
// Picture files (PNG, JPEG, TIFF, EXR and the rest OpenImageIO knows). OpenImageIO sits in a
// module loaded on the first call here (runtime/io/oiio/codec.h says why).
#include <filesystem>

#include "runtime/model/volume.h"

namespace mgr {

enum class PixelRead { Native, Float };

// A 2-D picture. Native: 8-bit stays 8-bit, 16-bit stays 16-bit, the rest becomes float;
// Float: everything becomes float, integers scaled to [0, 1]. The pixel count is checked
// against the memory budget before anything is allocated.
Image2D readImage2D(const std::filesystem::path& path, PixelRead read = PixelRead::Native);

// Writes through a temporary file and a rename. EXR and TIFF keep float values as they are;
// into PNG a float image goes normalized per channel to its own [min, max] (a u2x map's world
// coordinates, for looking at), 8- and 16-bit images as they are.
void writeImage2D(const Image2D& image, const std::filesystem::path& path);

// Writes `pixels` (rows top first, channels interleaved, of type `given`: U8, U16 or F32)
// stored as `stored`, through a temporary file and a rename; floats stored as integers are
// clamped to [0, 1] and scaled.
void writePixels(const std::filesystem::path& path, int width, int height, int channels, ScalarType stored,
                 ScalarType given, const void* pixels);

}  // namespace mgr
