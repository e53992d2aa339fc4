#pragma once
// Comparing rendered pictures: for golden-image tests and benchmark quality figures.
#include <filesystem>

#include "runtime/render/frame.h"

namespace mgr {

struct ImageDifference {
    double ssim = 0;        // mean structural similarity of luminance: Wang et al. 2004's 11 x 11 Gaussian window, sigma 1.5
    double meanError = 0;   // mean absolute difference per RGB channel, in [0, 1]
    double differing = 0;   // fraction of pixels with any channel off by more than 4/255
};

ImageDifference compareFrames(const Frame& a, const Frame& b);
// RGBA float from any file OpenImageIO reads (PNG, EXR, ...). Throws IoError.
Frame readFrame(const std::filesystem::path& file);

}  // namespace mgr
