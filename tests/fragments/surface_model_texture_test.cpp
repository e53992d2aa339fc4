#include <doctest/doctest.h>

#include "runtime/glsl/program_builder.h"
#include "runtime/io/mesh_io.h"
#include "runtime/model/texture.h"
#include "tests/fragments/textures.h"
#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {
std::string fragmentFile(const std::string& name) { return (shaderDir() / "fragments" / (name + ".glsl")).string(); }

// A 20 mm square facing the camera (in the x-z plane) whose vertices' v is 0.9 on the left and
// 0.1 on the right: every face crosses v's seam at 0 / 1. u runs 0.2 to 0.8 upward; t = 1.
Mesh seamQuad()
{
    Mesh m;
    m.positions = {{-10, 0, -10}, {10, 0, -10}, {10, 0, 10}, {-10, 0, 10}};
    m.uvt = {{0.2f, 0.9f, 1.0f}, {0.2f, 0.1f, 1.0f}, {0.8f, 0.1f, 1.0f}, {0.8f, 0.9f, 1.0f}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    m.computeNormals();
    return m;
}

Frame render(const std::string& dir, const std::string& color, const std::string& extra)
{
    auto f = loadYaml("mgr: 1\nnodes:\n"
                      "  quad: {type: shape.mesh, file: " + dir + "/quad.glb}\n"
                      "  base: {type: shader.fragment, file: " + fragmentFile("surface_color") + ", params: {rgba: [0, 0, 1, 1]}}\n" + extra +
                      "  s: {type: shader.surface, mesh: quad, color: " + color + "}\n"
                      "  view: {type: compositor.surface, surfaces: [s]}\n");
    FrameRequest r = headOn({48, 48});
    r.background = {0, 0, 0, 0};
    return renderView(*f, "view", r);
}
}  // namespace

TEST_CASE("fragments/surface_model_texture: the texture coordinates are the split mapping of the vertices' (u, v, t)")
{
    for (int axis = 0; axis < 3; ++axis) {
        CAPTURE(axis);
        for (const glm::vec3 uvt : {glm::vec3(0.3f, 0.2f, 1.0f), glm::vec3(0.7f, 0.8f, 1.0f), glm::vec3(0.5f, 0.4f, 0.4f)}) {
            const bool top = uvt.y <= 0.5f;
            const glm::vec3 split(uvt.x, top ? 2 * uvt.y : 2 - 2 * uvt.y, top ? 0.5f + uvt.z / 2 : 0.5f - uvt.z / 2);
            ProbeCase c;
            c.inputs["color"] = glm::vec4(0.0f, 0.0f, 1.0f, 1.0f);
            c.inputs["solid"] = rampTexture(axis);
            c.split = split;
            CHECK(runFragment("surface_model_texture", {}, c, "texel").r == doctest::Approx(rampTexture(axis)->sample(split).r).epsilon(2e-3));
        }
    }
}

TEST_CASE("fragments/surface_model_texture: a face across v's seam reads q from both sides' values, never from v = 0.5")
{
    TempDir dir;
    writeMesh(seamQuad(), dir / "quad.glb");
    // The ramp in q as a NRRD the scene reads (8-bit grey: red = q).
    Geometry g;
    g.size = {4, 32, 4};
    writeVolumeFile(dir / "q.nrrd", g, ScalarType::U8, [](int, int j, int) { return std::round(255.0 * (j + 0.5) / 32.0); });
    const std::string tex = "  ramp: {type: texture.file, file: " + (dir / "q.nrrd").string() + ", wrap: clamp}\n"
                            "  tex: {type: shader.fragment, file: " + fragmentFile("surface_model_texture") + ", inputs: {color: base.color, solid: ramp}}\n"
                            "  raw: {type: shader.fragment, file: " + fragmentFile("surface_uvt") + "}\n";
    const Frame textured = render(dir.path().string(), "tex.textured", tex), uvt = render(dir.path().string(), "raw.color", tex);
    int covered = 0, seamFaces = 0, wrong = 0;
    for (size_t i = 0; i < textured.rgba.size(); i += 4) {
        if (textured.rgba[i + 3] < 0.5f) continue;
        ++covered;
        seamFaces += std::abs(uvt.rgba[i + 1] - 0.5f) < 0.2f;  // v as interpolated: through 0.5 mid-face
        wrong += std::abs(textured.rgba[i] - 0.2f) > 0.03f;     // q = 2 - 2 (0.9) = 2 (0.1) = 0.2 everywhere
    }
    CAPTURE(covered);
    CAPTURE(seamFaces);
    CHECK(covered > 200);
    CHECK(seamFaces > covered / 4);  // the raw v does cross the seam's wrong way
    CHECK(wrong == 0);
}
