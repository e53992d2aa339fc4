#include <doctest/doctest.h>

#include "runtime/model/volume.h"
#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {
// 2 x 1 texels: red on the left half (s < 0.5), blue on the right.
PortValuePtr halves()
{
    auto image = std::make_shared<Image2D>();
    image->width = 2;
    image->height = 1;
    for (int v : {255, 0, 0, 255, 0, 0, 255, 255}) image->data.push_back(static_cast<std::byte>(v));
    return image;
}

glm::vec4 at(float u, float v, double repeatU)
{
    ProbeCase c;
    c.inputs["image"] = halves();
    c.uvt = {u, v, 1.0f};
    return runFragment("surface_uvt_texture", {{"repeat_u", repeatU}}, c);
}
}  // namespace

TEST_CASE("fragments/surface_uvt_texture: u runs along the image, repeats wrap it")
{
    CHECK(at(0.1f, 0.5f, 1.0).r == doctest::Approx(1.0).epsilon(0.02));
    CHECK(at(0.9f, 0.5f, 1.0).b == doctest::Approx(1.0).epsilon(0.02));
    // Two copies along u: u = 0.55 is the second copy's left edge, red again.
    CHECK(at(0.55f, 0.5f, 2.0).r == doctest::Approx(1.0).epsilon(0.05));
    CHECK(at(0.45f, 0.5f, 2.0).b == doctest::Approx(1.0).epsilon(0.05));
}
