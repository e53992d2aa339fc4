#include <doctest/doctest.h>

#include "runtime/model/catalog.h"
#include "runtime/model/texture.h"
#include "tests/fragments/textures.h"
#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;

TEST_CASE("fragments/model_texture: texture coordinates are the split mapping of (u, v, t), v = 0.2 and 0.8 meet as q = 0.4")
{
    auto f = loadYaml(kSlabScene);
    const auto catalog = f->evaluateAs<Catalog>("cat");
    const auto x2u = f->evaluate("cat.x2u");
    auto red = [&](int axis, float u, float v, float t) {
        ProbeCase c;
        c.inputs["color"] = glm::vec4(0.0f, 0.0f, 1.0f, 1.0f);
        c.inputs["solid"] = rampTexture(axis);
        c.inputs["x2u"] = x2u;
        c.position = catalog->toWorld(1, u, v, t);
        return runFragment("model_texture", {{"object", 1}}, c, "texel").r;
    };
    for (float u : {0.3f, 0.5f, 0.7f}) {
        CAPTURE(u);
        CHECK(red(0, u, 0.3f, 0.5f) == doctest::Approx(u).epsilon(0.04));  // p = u
        // q: 2v on the top, 2 - 2v on the bottom.
        CHECK(red(1, u, 0.2f, 0.6f) == doctest::Approx(0.4).epsilon(0.05));
        CHECK(red(1, u, 0.8f, 0.6f) == doctest::Approx(0.4).epsilon(0.05));
        // s: 0.5 + t/2 on the top, 0.5 - t/2 on the bottom.
        CHECK(red(2, u, 0.2f, 0.6f) == doctest::Approx(0.8).epsilon(0.05));
        CHECK(red(2, u, 0.8f, 0.6f) == doctest::Approx(0.2).epsilon(0.05));
        // The seed's seam (L2965): next to the medial sheet, from the top (v = 0.2) and from the
        // bottom (v = 0.8), q is 0.4 on both sides and s 0.5 -- never the 0.4 a plain v would
        // interpolate to (q = 0.8 there).
        for (float v : {0.2f, 0.8f}) {
            CAPTURE(v);
            CHECK(red(1, u, v, 0.1f) == doctest::Approx(0.4).epsilon(0.06));
            CHECK(red(2, u, v, 0.1f) == doctest::Approx(0.5).epsilon(0.06));
        }
    }
    // Outside the object: no texel, the colour unchanged.
    ProbeCase out;
    out.inputs["color"] = glm::vec4(0.0f, 0.0f, 1.0f, 1.0f);
    out.inputs["solid"] = rampTexture(0);
    out.inputs["x2u"] = x2u;
    out.position = {0, 0, 14};
    CHECK(runFragment("model_texture", {}, out, "texel").a == 0.0f);
    CHECK(runFragment("model_texture", {}, out, "textured").b == doctest::Approx(1.0f));
}

TEST_CASE("fragments/model_texture: the texture follows the object when it moves")
{
    // The same slab moved by (6, -4, 3) mm and turned 20 degrees: its catalog moves with it,
    // and a point at the same (u, v, t) has the same texel.
    auto still = loadYaml(kSlabScene);
    auto moved = loadYaml(kSlabScene + "  moved: {type: catalog.scene, shapes: [slab], reference: ell.labels,"
                                   " transform: {translate: [6, -4, 3], rotate: [0, 0, 20]}}\n");
    const auto a = still->evaluateAs<Catalog>("cat");
    const auto b = moved->evaluateAs<Catalog>("moved");
    auto texel = [&](SceneFixture& f, const std::string& catalog, const glm::vec3& x) {
        ProbeCase c;
        c.inputs["color"] = glm::vec4(0.0f);
        c.inputs["solid"] = rampTexture(0);
        c.inputs["x2u"] = f.evaluate(catalog + ".x2u");
        c.position = x;
        return runFragment("model_texture", {}, c, "texel").r;
    };
    for (float u : {0.25f, 0.5f, 0.75f}) {
        CAPTURE(u);
        const float here = texel(*still, "cat", a->toWorld(1, u, 0.3f, 0.5f));
        CHECK(here == doctest::Approx(u).epsilon(0.05));
        CHECK(texel(*moved, "moved", b->toWorld(1, u, 0.3f, 0.5f)) == doctest::Approx(here).epsilon(0.03));
    }
}
