#pragma once
#include <filesystem>

#include "runtime/model/volume.h"

namespace mgr {

// Any image OpenImageIO reads; 8-bit stays 8-bit, 16-bit stays 16-bit, the rest becomes float.
Image2D readImage2D(const std::filesystem::path& path);

// Writes through a temporary file and a rename. EXR and TIFF keep float values as they are;
// into PNG a float image goes normalized per channel to its own [min, max] (a u2x map's world
// coordinates, for looking at), 8- and 16-bit images as they are.
void writeImage2D(const Image2D& image, const std::filesystem::path& path);

}  // namespace mgr
