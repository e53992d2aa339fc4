#include "runtime/render/image_compare.h"

#include <algorithm>
#include <cmath>

#include "runtime/engine/scene_error.h"
#include "runtime/io/image2d_io.h"

namespace mgr {

namespace {

std::vector<double> luminance(const Frame& f)
{
    std::vector<double> out(static_cast<size_t>(f.size.x) * static_cast<size_t>(f.size.y));
    for (size_t i = 0; i < out.size(); ++i)
        out[i] = 0.2126 * f.rgba[4 * i] + 0.7152 * f.rgba[4 * i + 1] + 0.0722 * f.rgba[4 * i + 2];
    return out;
}

// Filters `image` (w x h) by the separable 11-tap Gaussian of sigma 1.5 (Wang et al. 2004;
// scikit-image's gaussian_weights: truncate 3.5 gives radius 5), where the window fits.
std::vector<double> gaussian(const std::vector<double>& image, int w, int h)
{
    constexpr int r = 5;
    double k[2 * r + 1], sum = 0;
    for (int i = -r; i <= r; ++i) sum += k[i + r] = std::exp(-i * i / (2.0 * 1.5 * 1.5));
    for (double& v : k) v /= sum;
    std::vector<double> rows(image.size(), 0.0), out(image.size(), 0.0);
    for (int y = 0; y < h; ++y)
        for (int x = r; x < w - r; ++x) {
            double v = 0;
            for (int i = -r; i <= r; ++i) v += k[i + r] * image[static_cast<size_t>(y * w + x + i)];
            rows[static_cast<size_t>(y * w + x)] = v;
        }
    for (int y = r; y < h - r; ++y)
        for (int x = r; x < w - r; ++x) {
            double v = 0;
            for (int i = -r; i <= r; ++i) v += k[i + r] * rows[static_cast<size_t>((y + i) * w + x)];
            out[static_cast<size_t>(y * w + x)] = v;
        }
    return out;
}

// Mean SSIM of luminance in [0, 1] (Wang et al. 2004): Gaussian-weighted local means,
// variances and covariance (population, not sample: scikit-image's use_sample_covariance
// false), K1 = 0.01, K2 = 0.03, L = 1, averaged over the pixels at least 5 from the border.
// Images smaller than the window are compared as one window.
double ssim(const Frame& a, const Frame& b)
{
    const auto la = luminance(a), lb = luminance(b);
    const int w = a.size.x, h = a.size.y;
    const double c1 = 0.01 * 0.01, c2 = 0.03 * 0.03;
    auto index = [&](double ma, double mb, double va, double vb, double cov) {
        return ((2 * ma * mb + c1) * (2 * cov + c2)) / ((ma * ma + mb * mb + c1) * (va + vb + c2));
    };
    if (w < 11 || h < 11) {
        double ma = 0, mb = 0, aa = 0, bb = 0, ab = 0;
        const double n = static_cast<double>(la.size());
        for (size_t k = 0; k < la.size(); ++k) ma += la[k] / n, mb += lb[k] / n, aa += la[k] * la[k] / n, bb += lb[k] * lb[k] / n, ab += la[k] * lb[k] / n;
        return n > 0 ? index(ma, mb, aa - ma * ma, bb - mb * mb, ab - ma * mb) : 1.0;
    }
    std::vector<double> aa(la.size()), bb(la.size()), ab(la.size());
    for (size_t k = 0; k < la.size(); ++k) aa[k] = la[k] * la[k], bb[k] = lb[k] * lb[k], ab[k] = la[k] * lb[k];
    const auto ma = gaussian(la, w, h), mb = gaussian(lb, w, h), maa = gaussian(aa, w, h), mbb = gaussian(bb, w, h), mab = gaussian(ab, w, h);
    double total = 0;
    int count = 0;
    for (int y = 5; y < h - 5; ++y)
        for (int x = 5; x < w - 5; ++x) {
            const size_t k = static_cast<size_t>(y * w + x);
            total += index(ma[k], mb[k], maa[k] - ma[k] * ma[k], mbb[k] - mb[k] * mb[k], mab[k] - ma[k] * mb[k]);
            ++count;
        }
    return total / count;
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
    const Image2D image = readImage2D(file, PixelRead::Float);
    const auto* pixels = reinterpret_cast<const float*>(image.data.data());
    const size_t n = static_cast<size_t>(image.width) * static_cast<size_t>(image.height);
    const size_t channels = static_cast<size_t>(image.channels);
    Frame f;
    f.size = {image.width, image.height};
    f.rgba.assign(n * 4, 1.0f);
    for (size_t i = 0; i < n; ++i)
        for (size_t c = 0; c < std::min<size_t>(channels, 4); ++c) f.rgba[4 * i + c] = pixels[i * channels + c];
    if (channels < 3)  // grey: copy into g and b
        for (size_t i = 0; i < n; ++i) f.rgba[4 * i + 1] = f.rgba[4 * i + 2] = f.rgba[4 * i];
    return f;
}

}  // namespace mgr
