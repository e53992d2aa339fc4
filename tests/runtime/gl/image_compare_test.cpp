#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <random>

#include "runtime/render/image_compare.h"

using namespace mgr;

namespace {

Frame grey(int w, int h, const std::function<double(int, int)>& value)
{
    Frame f;
    f.size = {w, h};
    f.rgba.resize(4 * static_cast<size_t>(w * h));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float v = static_cast<float>(value(x, y));
            float* p = &f.rgba[4 * static_cast<size_t>(y * w + x)];
            p[0] = p[1] = p[2] = v;
            p[3] = 1.0f;
        }
    return f;
}

}  // namespace

TEST_CASE("runtime/image_compare: SSIM is 1 for the same image and follows Wang et al.'s formula on flat ones")
{
    const Frame a = grey(40, 30, [](int x, int y) { return 0.5 + 0.3 * std::sin(x * 0.4) * std::cos(y * 0.3); });
    CHECK(compareFrames(a, a).ssim == doctest::Approx(1.0));
    // Flat images: no variance, so SSIM is the luminance term (2 mu_a mu_b + C1) / (mu_a^2 + mu_b^2 + C1).
    const double c1 = 0.01 * 0.01;
    const Frame p = grey(32, 32, [](int, int) { return 0.5; }), q = grey(32, 32, [](int, int) { return 0.6; });
    CHECK(compareFrames(p, q).ssim == doctest::Approx((2 * 0.5 * 0.6 + c1) / (0.25 + 0.36 + c1)).epsilon(1e-6));  // 0.6 is a float here
    // A flat image against a structured one of the same mean loses the structure term.
    const Frame stripes = grey(32, 32, [](int x, int) { return x % 2 ? 0.7 : 0.3; });
    CHECK(compareFrames(p, stripes).ssim < 0.1);
}

TEST_CASE("runtime/image_compare: SSIM falls as noise grows, and a one-pixel shift of fine detail costs more than a brightness change")
{
    std::mt19937 random(7);
    std::normal_distribution<double> noise(0.0, 1.0);
    const Frame a = grey(64, 64, [](int x, int y) { return 0.5 + 0.25 * std::sin(x * 0.5) * std::sin(y * 0.35); });
    double last = 1.0;
    for (double sigma : {0.02, 0.05, 0.1, 0.2}) {
        const Frame b = grey(64, 64, [&](int x, int y) { return 0.5 + 0.25 * std::sin(x * 0.5) * std::sin(y * 0.35) + sigma * noise(random); });
        const double s = compareFrames(a, b).ssim;
        CAPTURE(sigma);
        CHECK(s < last);
        last = s;
    }
    const Frame brighter = grey(64, 64, [](int x, int y) { return 0.52 + 0.25 * std::sin(x * 0.5) * std::sin(y * 0.35); });
    const Frame shifted = grey(64, 64, [](int x, int y) { return 0.5 + 0.25 * std::sin((x + 3) * 0.5) * std::sin(y * 0.35); });
    CHECK(compareFrames(a, brighter).ssim > 0.99);
    CHECK(compareFrames(a, shifted).ssim < compareFrames(a, brighter).ssim - 0.2);
}
