#include <doctest/doctest.h>

#include <cmath>

#include "runtime/glsl/program_builder.h"
#include "runtime/model/texture.h"
#include "tests/fragments/textures.h"
#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {
// The CPU's copy of shaders/lib/bump.glsl, world mapping with transform x -> x * scale.
glm::vec3 tipped(const Texture3D& t, float scale, glm::vec3 x, glm::vec3 n, float step, float strength)
{
    const glm::vec3 a = glm::abs(n);
    const glm::vec3 axis = a.x <= a.y && a.x <= a.z ? glm::vec3(1, 0, 0) : a.y <= a.z ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 1);
    const glm::vec3 tangent = glm::normalize(axis - glm::dot(axis, n) * n), b = glm::cross(n, tangent);
    auto height = [&](glm::vec3 at) { return glm::dot(glm::vec3(t.sample(at * scale)), glm::vec3(0.299f, 0.587f, 0.114f)); };
    const float r = height(x);
    return glm::normalize(n + strength * (r - height(x + step * tangent)) * tangent + strength * (r - height(x + step * b)) * b);
}

struct Bumped {
    glm::vec3 gradient, cutNormal;
};

Bumped bump(const std::shared_ptr<Texture3D>& t, glm::vec3 position, glm::vec3 gradient, glm::vec3 cutNormal, double strength,
            double step = 0.5)
{
    ProbeCase c;
    c.inputs["gradient"] = gradient;
    c.inputs["solid"] = t;
    c.inputs["cut_normal"] = cutNormal;
    c.position = position;
    const Json params = {{"transform", {{"scale", 0.1}}}, {"strength", strength}, {"step", step}};
    return {glm::vec3(runFragment("bump", params, c, "bumped_gradient")), glm::vec3(runFragment("bump", params, c, "bumped_cut_normal"))};
}

void checkClose(glm::vec3 a, glm::vec3 b, float tolerance)
{
    for (int i = 0; i < 3; ++i) CHECK(a[i] == doctest::Approx(b[i]).epsilon(tolerance).scale(1.0));
}

std::string fragmentFile(const std::string& name) { return (shaderDir() / "fragments" / (name + ".glsl")).string(); }
}  // namespace

TEST_CASE("fragments/bump: strength 0 or a constant texture leaves the gradient and the cut normal unchanged")
{
    const glm::vec3 gradient(3.0f, -40.0f, 12.0f), cut = glm::normalize(glm::vec3(0.3f, 0.1f, -1.0f));
    for (const glm::vec3 x : {glm::vec3(1.3f, 2.9f, -4.0f), glm::vec3(17.0f, -3.5f, 8.25f)}) {
        for (const Bumped& b : {bump(waveTexture(), x, gradient, glm::vec3(0.0f), 0.0), bump(flatTexture({0.6f, 0.3f, 0.2f, 1.0f}), x, gradient, glm::vec3(0.0f), 20.0)}) {
            checkClose(b.gradient, gradient, 1e-5f);
            checkClose(b.cutNormal, glm::vec3(0.0f), 1e-6f);
        }
        for (const Bumped& b : {bump(waveTexture(), x, gradient, cut, 0.0), bump(flatTexture({0.6f, 0.3f, 0.2f, 1.0f}), x, gradient, cut, 20.0)}) {
            checkClose(b.cutNormal, cut, 1e-5f);
            checkClose(b.gradient, gradient, 1e-5f);  // on a cap the gradient is not what is lit
        }
    }
}

TEST_CASE("fragments/bump: the normal tips as the seed's corrected Program 9 says, unit length, against the height's rise")
{
    const auto t = waveTexture();
    const float strength = 6.0f, step = 0.5f;
    // Cut normals of every kind: along an axis, and oblique ones whose tangent is each axis.
    for (const glm::vec3 n : {glm::vec3(0, 0, 1), glm::normalize(glm::vec3(1, 0.1f, 0.5f)), glm::normalize(glm::vec3(0.2f, 1, 0.6f)),
                              glm::normalize(glm::vec3(0.7f, 0.6f, 0.1f))}) {
        for (const glm::vec3 x : {glm::vec3(1.3f, 2.9f, -4.0f), glm::vec3(7.4f, 11.0f, 3.0f), glm::vec3(-2.5f, 5.5f, 0.5f)}) {
            CAPTURE(n.x);
            CAPTURE(x.x);
            const glm::vec3 gpu = bump(t, x, glm::vec3(0.0f), n, strength, step).cutNormal;
            CHECK(glm::length(gpu) == doctest::Approx(1.0f).epsilon(1e-4));
            checkClose(gpu, tipped(*t, 0.1f, x, n, step, strength), 0.01f);
            CHECK(glm::length(gpu - n) > 0.02f);  // the waves tip it
        }
    }
    // On a face with normal z at the origin the height rises along x (the sine at p = 0): the
    // normal tips toward -x; along y the cosine is at its crest, flat.
    const glm::vec3 flat = bump(t, {0.0f, 0.0f, 0.0f}, glm::vec3(0.0f), {0, 0, 1}, strength, step).cutNormal;
    CHECK(flat.x < -0.1f);
    CHECK(std::abs(flat.y) < 0.05f);
}

TEST_CASE("fragments/bump: off caps the gradient turns as the boundary's normal tips, its length kept")
{
    const auto t = waveTexture();
    const glm::vec3 gradient(0.0f, 0.0f, -25.0f);  // the boundary's normal is +z
    for (const glm::vec3 x : {glm::vec3(1.3f, 2.9f, -4.0f), glm::vec3(7.4f, 11.0f, 3.0f)}) {
        const Bumped b = bump(t, x, gradient, glm::vec3(0.0f), 6.0);
        CHECK(glm::length(b.gradient) == doctest::Approx(25.0f).epsilon(1e-4));
        checkClose(-b.gradient / 25.0f, tipped(*t, 0.1f, x, {0, 0, 1}, 0.5f, 6.0f), 0.01f);
        checkClose(b.cutNormal, glm::vec3(0.0f), 1e-6f);
    }
}

TEST_CASE("fragments/bump: in the ray caster a bumped sphere changes inside its silhouette only, and on a cut plane")
{
    auto scene = [](const std::string& strength) {
        return "mgr: 1\nnodes:\n"
               "  p: {type: image.phantom, kind: ellipsoid, size: [40, 40, 40], spacing: [1, 1, 1], ellipsoid: {radii: [14, 14, 14], value: 1000}}\n"
               "  bumps: {type: texture.procedural, kind: noise, cells: 4, size: 32}\n"
               "  v: {type: shader.fragment, file: " + fragmentFile("sample") + ", inputs: {volume: p.intensity}}\n"
               "  g: {type: shader.fragment, file: " + fragmentFile("gradient") + ", inputs: {volume: p.intensity}}\n"
               "  tf: {type: transfer.function, points: [[0, 0.8, 0.7, 0.6, 0], [400, 0.8, 0.7, 0.6, 0], [600, 0.8, 0.7, 0.6, 1]]}\n"
               "  c: {type: shader.fragment, file: " + fragmentFile("tf1d") + ", inputs: {value: v.value, lut: tf}}\n"
               "  b: {type: shader.fragment, file: " + fragmentFile("bump") + ", inputs: {gradient: g.gradient, solid: bumps},"
               " params: {strength: " + strength + ", transform: {scale: 0.06}}}\n"
               "  lit: {type: shader.fragment, file: " + fragmentFile("phong") + ", inputs: {color: c.color, gradient: b.bumped_gradient,"
               " cut_normal: b.bumped_cut_normal}, params: {specular: 0, min_gradient: 0}}\n"
               "  pc: {type: transfer.function, points: [[0, 0.5, 0.5, 0.5, 1], [1000, 0.5, 0.5, 0.5, 1]]}\n"
               "  plane_color: {type: shader.fragment, file: " + fragmentFile("tf1d") + ", inputs: {value: v.value, lut: pc}}\n"
               "  plane_lit: {type: shader.fragment, file: " + fragmentFile("phong") + ", inputs: {color: plane_color.color, gradient: b.bumped_gradient,"
               " cut_normal: b.bumped_cut_normal}, params: {specular: 0, min_gradient: 0}}\n"
               "  cut: {type: shape.plane, orientation: coronal, position: -16}\n"
               "  section: {type: shader.plane, plane: cut, volume: p.intensity, color: plane_lit.shaded, clipped: false}\n"
               "  view: {type: compositor.raycast, volume: p.intensity, color: lit.shaded, jitter: 0, step: 0.5, surfaces: [section]}\n";
    };
    FrameRequest r = headOn();
    auto plain = loadYaml(scene("0"));
    auto bumped = loadYaml(scene("8"));
    // Seen from above the coronal plane at y = -16 is edge-on and the sphere shows; seen from
    // the front (along +y) the plane lies in front of the sphere and covers the view.
    r.camera.elevation = 89.0;
    const Frame top0 = renderView(*plain, "view", r), top1 = renderView(*bumped, "view", r);
    int inside = 0, changed = 0, changedOutside = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            const size_t i = 4 * static_cast<size_t>(y * 64 + x);
            const bool sphere = top0.rgba[i + 0] > 0.02f;
            const float d = std::abs(top1.rgba[i] - top0.rgba[i]) + std::abs(top1.rgba[i + 1] - top0.rgba[i + 1]);
            inside += sphere;
            if (d > 0.03f) (sphere ? changed : changedOutside)++;
        }
    CAPTURE(inside);
    CAPTURE(changed);
    CHECK(inside > 300);
    CHECK(changed > inside / 4);
    CHECK(changedOutside == 0);
    // The cut plane head-on: flat and evenly lit unbumped, mottled bumped, on the plane's pixels.
    r.camera.elevation = 0.0;
    const Frame front0 = renderView(*plain, "view", r), front1 = renderView(*bumped, "view", r);
    auto spread = [&](const Frame& f) {
        double sum = 0, squares = 0, n = 0;
        for (size_t i = 0; i < f.rgba.size(); i += 4)
            if (front0.rgba[i] > 0.02f) {
                sum += f.rgba[i];
                squares += f.rgba[i] * f.rgba[i];
                ++n;
            }
        return n > 0 ? std::sqrt(std::max(0.0, squares / n - (sum / n) * (sum / n))) : 0.0;
    };
    int plane = 0;
    for (size_t i = 0; i < front0.rgba.size(); i += 4) plane += front0.rgba[i] > 0.02f;
    CAPTURE(plane);
    CHECK(plane > 1000);  // the box's face, 40 of the view's ~60 mm: most of the frame
    const double flat = spread(front0), rough = spread(front1);
    CAPTURE(flat);
    CAPTURE(rough);
    CHECK(flat < 0.01);
    CHECK(rough > 0.015);
    CHECK(rough > 4 * flat);
}
