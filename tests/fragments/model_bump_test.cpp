#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "runtime/glsl/program_builder.h"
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

TEST_CASE("fragments/model_bump: in the ray caster, run only in its object's box or on caps, the picture is every sample's")
{
    // The catalogued tube cut open by a coronal clip with caps: model_texture and model_bump on
    // object 1 (their boxes) and bump on the caps only (the cap stretch), ray cast with the
    // region switch and without it.
    const std::string dir = (shaderDir() / "fragments").string();
    auto scene = [&](const std::string& extra, bool methods) {
        return std::string("mgr: 1\nnodes:\n"
               "  arc: {type: image.phantom, kind: tube}\n"
               "  tube: {type: shape.medial, fit: {labels: arc.labels, kind: tube, grid: [14, 1], spokes: 16}}\n"
               "  cat: {type: catalog.scene, shapes: [tube], reference: arc.labels}\n"
               "  grain: {type: texture.procedural, kind: noise, cells: 4, size: 32}\n"
               "  v: {type: shader.fragment, file: " + dir + "/sample.glsl, inputs: {volume: arc.intensity}}\n"
               "  g: {type: shader.fragment, file: " + dir + "/gradient.glsl, inputs: {volume: arc.intensity}}\n"
               "  tf: {type: transfer.function, points: [[-1000, 0.8, 0.7, 0.6, 0], [0, 0.8, 0.7, 0.6, 0.02], [1000, 0.8, 0.7, 0.6, 0.3]]}\n"
               "  c: {type: shader.fragment, file: " + dir + "/tf1d.glsl, inputs: {value: v.value, lut: tf}}\n"
               "  tex: {type: shader.fragment, file: " + dir + "/model_texture.glsl, inputs: {color: c.color, solid: grain, x2u: cat.x2u}, params: {object: 1, transform: {scale: [3, 2, 1]}}}\n"
               "  caps: {type: shader.fragment, file: " + dir + "/bump.glsl, inputs: {gradient: g.gradient, solid: grain}, params: {boundaries: false, strength: 8, transform: {scale: 0.1}}}\n"
               "  relief: {type: shader.fragment, file: " + dir + "/model_bump.glsl, inputs: {gradient: caps.bumped_gradient, solid: grain, x2u: cat.x2u, cut_normal: caps.bumped_cut_normal}, params: {object: 1, strength: 8}}\n"
               "  lit: {type: shader.fragment, file: " + dir + "/phong.glsl, inputs: {color: ") +
               (methods ? "tex.textured, gradient: relief.bumped_gradient, cut_normal: relief.bumped_cut_normal" : "c.color, gradient: g.gradient") +
               "}, params: {min_gradient: 20}}\n"
               "  front: {type: shape.plane, orientation: coronal, position: 0, flip: true}\n"
               "  view: {type: compositor.raycast, volume: arc.intensity, color: lit.shaded, step: 0.5, clip: [front], cap: 2" + extra + "}\n";
    };
    auto bounded = loadYaml(scene("", true)), everywhere = loadYaml(scene(", regions: off", true)), bare = loadYaml(scene("", false));
    CHECK(bounded->evaluate("view")->describe().find("1 region boxes") != std::string::npos);
    for (double azimuth : {0.0, 35.0}) {
        FrameRequest r;
        r.size = {64, 64};
        r.camera.azimuth = azimuth;
        r.camera.elevation = 20;
        const Frame a = renderView(*bounded, "view", r), b = renderView(*everywhere, "view", r), c = renderView(*bare, "view", r);
        double most = 0, fromBare = 0;
        for (size_t i = 0; i < a.rgba.size(); ++i) {
            most = std::max(most, double(std::abs(a.rgba[i] - b.rgba[i])));
            fromBare = std::max(fromBare, double(std::abs(a.rgba[i] - c.rgba[i])));
        }
        CAPTURE(azimuth);
        CHECK(most == 0.0);
        CHECK(fromBare > 0.1);  // the methods show
    }
}
