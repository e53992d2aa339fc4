#include "runtime/render/image_compare.h"

#include <OpenImageIO/imageio.h>

#include <cmath>

#include "runtime/engine/scene_error.h"

namespace mgr {

namespace {

std::vector<double> luminance(const Frame& f)
{
    std::vector<double> out(static_cast<size_t>(f.size.x) * static_cast<size_t>(f.size.y));
    for (size_t i = 0; i < out.size(); ++i)
        out[i] = 0.2126 * f.rgba[4 * i] + 0.7152 * f.rgba[4 * i + 1] + 0.0722 * f.rgba[4 * i + 2];
    return out;
}

// SSIM over 8 x 8 windows stepped by 4, luminance in [0, 1]; C1, C2 as in the paper.
double ssim(const Frame& a, const Frame& b)
{
    const auto la = luminance(a), lb = luminance(b);
    const int w = a.size.x, h = a.size.y, n = 8;
    const double c1 = 0.01 * 0.01, c2 = 0.03 * 0.03;
    double total = 0;
    int windows = 0;
    for (int y = 0; y + n <= h; y += 4)
        for (int x = 0; x + n <= w; x += 4) {
            double ma = 0, mb = 0, va = 0, vb = 0, cov = 0;
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i) {
                    const size_t k = static_cast<size_t>((y + j) * w + x + i);
                    ma += la[k];
                    mb += lb[k];
                }
            ma /= n * n;
            mb /= n * n;
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i) {
                    const size_t k = static_cast<size_t>((y + j) * w + x + i);
                    va += (la[k] - ma) * (la[k] - ma);
                    vb += (lb[k] - mb) * (lb[k] - mb);
                    cov += (la[k] - ma) * (lb[k] - mb);
                }
            va /= n * n - 1;
            vb /= n * n - 1;
            cov /= n * n - 1;
            total += ((2 * ma * mb + c1) * (2 * cov + c2)) / ((ma * ma + mb * mb + c1) * (va + vb + c2));
            ++windows;
        }
    return windows ? total / windows : 1.0;
}

}  // namespace

ImageDifference compareFrames(const Frame& a, const Frame& b)
{
    if (a.size != b.size)
        throw IoError("images differ in size: " + std::to_string(a.size.x) + " x " + std::to_string(a.size.y) + " and " +
                      std::to_string(b.size.x) + " x " + std::to_string(b.size.y));
    ImageDifference d;
    const size_t pixels = static_cast<size_t>(a.size.x) * static_cast<size_t>(a.size.y);
    size_t differing = 0;
    for (size_t i = 0; i < pixels; ++i) {
        bool off = false;
        for (int c = 0; c < 3; ++c) {
            const double e = std::abs(static_cast<double>(a.rgba[4 * i + c]) - b.rgba[4 * i + c]);
            d.meanError += e;
            off = off || e > 4.0 / 255;
        }
        differing += off;
    }
    d.meanError /= 3.0 * pixels;
    d.differing = static_cast<double>(differing) / pixels;
    d.ssim = ssim(a, b);
    return d;
}

Frame readFrame(const std::filesystem::path& file)
{
    auto in = OIIO::ImageInput::open(file.string());
    if (!in) throw IoError("'" + file.string() + "': cannot read: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    Frame f;
    f.size = {spec.width, spec.height};
    std::vector<float> pixels(static_cast<size_t>(spec.width) * spec.height * spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data()))
        throw IoError("'" + file.string() + "': cannot read the pixels: " + in->geterror());
    f.rgba.assign(static_cast<size_t>(spec.width) * spec.height * 4, 1.0f);
    for (size_t i = 0; i < static_cast<size_t>(spec.width) * spec.height; ++i)
        for (int c = 0; c < std::min(spec.nchannels, 4); ++c) f.rgba[4 * i + c] = pixels[i * spec.nchannels + c];
    if (spec.nchannels < 3)  // grey: copy into g and b
        for (size_t i = 0; i < static_cast<size_t>(spec.width) * spec.height; ++i) f.rgba[4 * i + 1] = f.rgba[4 * i + 2] = f.rgba[4 * i];
    return f;
}

}  // namespace mgr
