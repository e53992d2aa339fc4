#include <doctest/doctest.h>

#include "runtime/model/texture.h"
#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {
// 8^3 texels, red a hash of the texel.
std::shared_ptr<Texture3D> hashed()
{
    auto t = std::make_shared<Texture3D>(Texture3D::allocate({8, 8, 8}, Wrap::Repeat));
    for (int z = 0; z < 8; ++z)
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 8; ++x) t->at(x, y, z) = {static_cast<float>((x * 7 + y * 13 + z * 29) % 17) / 16.0f, 0.3f, 0.6f, 1.0f};
    return t;
}

glm::vec4 run(const std::string& fragment, glm::vec3 position, double amount = 1.0)
{
    ProbeCase c;
    c.inputs["color"] = glm::vec4(0.9f, 0.1f, 0.1f, 0.4f);
    c.inputs["solid"] = hashed();
    c.position = position;
    return runFragment(fragment, {{"transform", {{"scale", 0.1}, {"rotate", {0, 30, 0}}}}, {"amount", amount}}, c);
}
}  // namespace

TEST_CASE("fragments/surface_solid_texture: a surface point gets the texel the volume's solid_texture gives at the same place")
{
    const auto t = hashed();
    for (const glm::vec3 x : {glm::vec3(3.1f, 4.7f, 5.5f), glm::vec3(-13.0f, 8.2f, 25.5f), glm::vec3(40.0f, -2.0f, -9.9f)}) {
        CAPTURE(x.x);
        const glm::vec4 surface = run("surface_solid_texture", x), volume = run("solid_texture", x);
        for (int i = 0; i < 4; ++i) CHECK(surface[i] == doctest::Approx(volume[i]).epsilon(1e-5));
        CHECK(surface.a == doctest::Approx(0.4f));  // the input's opacity stays
        // amount 0.5: halfway between the input's colour and the texel's.
        CHECK(run("surface_solid_texture", x, 0.5).r == doctest::Approx(0.5f * (0.9f + surface.r)).epsilon(1e-3));
    }
}
