#include <doctest/doctest.h>

#include <cmath>

#include "runtime/model/catalog.h"
#include "runtime/model/texture.h"
#include "tests/fragments/textures.h"
#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {
// A texture whose height is a sine of p only: ridges across u.
std::shared_ptr<Texture3D> ridges(float amplitude)
{
    auto t = std::make_shared<Texture3D>(Texture3D::allocate({32, 4, 4}, Wrap::Repeat));
    for (int z = 0; z < 4; ++z)
        for (int y = 0; y < 4; ++y)
            for (int x = 0; x < 32; ++x) {
                const float r = 0.5f + amplitude * std::sin(6.2831853f * 2.0f * (x + 0.5f) / 32.0f);
                t->at(x, y, z) = {r, r, r, 1.0f};
            }
    return t;
}

struct Probe {
    std::unique_ptr<SceneFixture> scene = loadYaml(kSlabScene);
    std::shared_ptr<const Catalog> catalog = scene->evaluateAs<Catalog>("cat");
    PortValuePtr x2u = scene->evaluate("cat.x2u");

    glm::vec3 cutNormal(const std::shared_ptr<Texture3D>& t, glm::vec3 x, glm::vec3 n, double strength, int object = 1) const
    {
        ProbeCase c;
        c.inputs["gradient"] = glm::vec3(0.0f);
        c.inputs["solid"] = t;
        c.inputs["x2u"] = x2u;
        c.inputs["cut_normal"] = n;
        c.position = x;
        return glm::vec3(runFragment("model_bump", {{"object", object}, {"strength", strength}, {"step", 0.5}}, c, "bumped_cut_normal"));
    }
};
}  // namespace

TEST_CASE("fragments/model_bump: strength 0, a constant texture, or a point outside the object leave the normal unchanged")
{
    const Probe p;
    const glm::vec3 n = glm::normalize(glm::vec3(0.2f, -0.3f, 1.0f));
    for (const glm::vec3 x : {p.catalog->toWorld(1, 0.4f, 0.2f, 0.5f), p.catalog->toWorld(1, 0.6f, 0.7f, 0.8f)}) {
        for (const glm::vec3 b : {p.cutNormal(ridges(0.4f), x, n, 0.0), p.cutNormal(ridges(0.0f), x, n, 30.0)})
            for (int i = 0; i < 3; ++i) CHECK(b[i] == doctest::Approx(n[i]).epsilon(1e-5).scale(1.0));
        CHECK(glm::length(p.cutNormal(ridges(0.4f), x, n, 8.0) - n) > 0.02f);  // inside, the ridges tip it
        const glm::vec3 other = p.cutNormal(ridges(0.4f), x, n, 8.0, 2);        // no object 2
        for (int i = 0; i < 3; ++i) CHECK(other[i] == doctest::Approx(n[i]).epsilon(1e-5).scale(1.0));
    }
    const glm::vec3 outside = p.cutNormal(ridges(0.4f), {0, 0, 14}, n, 8.0);
    for (int i = 0; i < 3; ++i) CHECK(outside[i] == doctest::Approx(n[i]).epsilon(1e-5).scale(1.0));
}

TEST_CASE("fragments/model_bump: ridges across u tip the normal along the object's own u, whatever the world's axes")
{
    const Probe p;
    // On a face with normal z through the slab's middle, a sine of u tips the normal along
    // the world direction of u (the slab's long axis, x here), one way or the other, and
    // hardly across it.
    int along = 0, total = 0;
    for (float u : {0.2f, 0.3f, 0.45f, 0.55f, 0.7f, 0.8f}) {
        const glm::vec3 x = p.catalog->toWorld(1, u, 0.25f, 0.3f);
        const glm::vec3 du = glm::normalize(p.catalog->toWorld(1, u + 0.02f, 0.25f, 0.3f) - x);
        const glm::vec3 tip = p.cutNormal(ridges(0.4f), x, {0, 0, 1}, 8.0) - glm::vec3(0, 0, 1);
        CAPTURE(u);
        if (glm::length(tip) < 0.02f) continue;  // at a ridge's crest the slope is 0
        ++total;
        const glm::vec3 inPlane = glm::normalize(glm::vec3(du.x, du.y, 0.0f));
        along += std::abs(glm::dot(glm::normalize(glm::vec3(tip.x, tip.y, 0.0f)), inPlane)) > 0.9f;
    }
    CAPTURE(total);
    CHECK(total >= 4);
    CHECK(along == total);
}
