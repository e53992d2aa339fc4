#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include "runtime/render/image_compare.h"
#include "tests/support/harness.h"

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

namespace {

// numpy's legacy RandomState: MT19937 seeded by init_genrand, doubles of 53 bits, and normals by
// Marsaglia's polar method, the second of each pair kept for the next call (numpy's legacy_gauss).
class NumpyLegacyNormal {
public:
    explicit NumpyLegacyNormal(std::uint32_t seed) : mt_(seed) {}
    double operator()()
    {
        if (cached_) {
            cached_ = false;
            return gauss_;
        }
        double x1, x2, r2;
        do {
            x1 = 2.0 * uniform() - 1.0;
            x2 = 2.0 * uniform() - 1.0;
            r2 = x1 * x1 + x2 * x2;
        } while (r2 >= 1.0 || r2 == 0.0);
        const double f = std::sqrt(-2.0 * std::log(r2) / r2);
        gauss_ = f * x1;
        cached_ = true;
        return f * x2;
    }

private:
    double uniform()
    {
        const std::uint32_t a = mt_() >> 5, b = mt_() >> 6;
        return (a * 67108864.0 + b) / 9007199254740992.0;
    }
    std::mt19937 mt_;
    bool cached_ = false;
    double gauss_ = 0.0;
};

}  // namespace

// scikit-image's reference pair and value: its camera image and a noisy copy, against IPOL's
// imdiff (Getreuer 2011, an implementation independent of scikit-image's), computed for the
// camera image Debian's python3-skimage 0.19 ships ("Values for current data.camera()",
// skimage/metrics/tests/test_structural_similarity.py, test_gaussian_structural_similarity_vs_IPOL).
// The older mssim_matlab_output.npz (0.3273, Wang's MATLAB code) was computed for the camera
// image scikit-image replaced in 0.18, so it no longer applies (docs/rendering.md).
TEST_CASE("runtime/image_compare: SSIM matches IPOL's imdiff on scikit-image's camera and its noisy copy")
{
    if (!mgr::test::haveSampleData()) {
        MESSAGE("skipped: run tools/fetch-data.sh");
        return;
    }
    const Frame camera = readFrame(std::filesystem::path(MGR_DATA_DIR) / "textures" / "camera.png");
    REQUIRE(camera.size == glm::ivec2(512, 512));
    // scikit-image's test pair: np.random.seed(5); clip(cam + 20 * randn(512, 512), 0, 255) as uint8.
    NumpyLegacyNormal randn(5);
    CHECK(randn() == doctest::Approx(0.44122749));  // numpy: RandomState(5).randn(3)
    CHECK(randn() == doctest::Approx(-0.33087015));
    randn = NumpyLegacyNormal(5);
    Frame noisy = camera;
    for (std::size_t i = 0; i < static_cast<std::size_t>(512 * 512); ++i) {
        const double value = std::clamp(std::round(camera.rgba[4 * i] * 255.0) + 20.0 * randn(), 0.0, 255.0);
        const float grey = static_cast<float>(std::trunc(value) / 255.0);  // numpy's astype(uint8) truncates
        for (int c = 0; c < 3; ++c) noisy.rgba[4 * i + c] = grey;
    }
    const double ipol = 0.357959091663361;
    const double ssim = compareFrames(camera, noisy).ssim;
    MESSAGE("MGR " << ssim << ", IPOL imdiff " << ipol);
    CHECK(ssim == doctest::Approx(ipol).epsilon(1e-4));  // scikit-image asserts 3 decimals
    CHECK(compareFrames(noisy, camera).ssim == doctest::Approx(ssim));  // symmetric
}
