#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "runtime/glsl/program_builder.h"
#include "runtime/model/catalog.h"
#include "runtime/io/volume_io.h"
#include "runtime/model/texture.h"
#include "tests/fragments/textures.h"
#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {
std::string fragmentFile(const std::string& name) { return (shaderDir() / "fragments" / (name + ".glsl")).string(); }

// The bent tube phantom catalogued, an opaque blue base, and a coronal slice through the arc.
const std::string kScene =
    "mgr: 1\nnodes:\n"
    "  arc: {type: image.phantom, kind: tube}\n"
    "  tube: {type: shape.medial, fit: {labels: arc.labels, kind: tube, grid: [14, 1], spokes: 16}}\n"
    "  cat: {type: catalog.scene, shapes: [tube], reference: arc.labels}\n"
    "  base: {type: shader.fragment, source: \"/*--- mgr-fragment\\nname: blue\\nstage: classify\\noutputs:\\n  color: {type: vec4}\\n---*/\\n"
    "void mgr_blue(out vec4 color) { color = vec4(0.0, 0.0, 1.0, 1.0); }\\n\"}\n";

std::string sliceOf(const std::string& color)
{
    return "  view: {type: compositor.slice_view, volume: arc.intensity, orientation: coronal, color: " + color + "}\n";
}

glm::vec4 pixel(const Frame& f, int x, int y)
{
    const size_t at = 4 * static_cast<size_t>(y * f.size.x + x);
    return {f.rgba[at], f.rgba[at + 1], f.rgba[at + 2], f.rgba[at + 3]};
}
}  // namespace

TEST_CASE("nodes/shader.rules: the first rule whose region holds gives the colour, the base everywhere else")
{
    // Red inside catalog object 1 (t <= 1); green on label 1 (the tube's voxels) where the
    // object rule does not hold; the base (blue) elsewhere.
    auto f = loadYaml(kScene +
                      "  look:\n    type: shader.rules\n    base: base.color\n    x2u: cat.x2u\n    labels: arc.labels\n"
                      "    rules:\n      - {object: 1, color: [1, 0, 0, 1]}\n      - {label: 1, color: [0, 1, 0, 1]}\n" +
                      sliceOf("look.color"));
    const auto catalog = f->evaluateAs<Catalog>("cat");
    const auto labels = f->evaluateAs<Labels>("arc.labels");
    const auto source = f->evaluateAs<FrameSource>("view");
    FrameRequest r;
    r.size = {96, 96};
    const Frame frame = source->render(r);
    int counts[3] = {0, 0, 0};  // object, label, base
    for (int y = 1; y < r.size.y; y += 2)
        for (int x = 1; x < r.size.x; x += 2) {
            const glm::dvec3 world = *source->worldAt({x + 0.5, y + 0.5}, r.size);
            const Catalog::Sample s = catalog->at(world);
            const double stored = labels->sampleNearest(world);  // NaN outside the grid
            const int label = std::isnan(stored) ? 0 : static_cast<int>(stored);
            const glm::vec4 c = pixel(frame, x, y);
            CAPTURE(x);
            CAPTURE(y);
            // Away from the object's and the label's edges (the GPU interpolates, the CPU takes the nearest voxel).
            const bool object = s.object == 1 && s.t < 0.8f, other = s.object == 0 && label == 0;
            if (object) {
                CHECK(c.r > 0.9f);
                ++counts[0];
            }
            if (other) {
                CHECK(c.b > 0.9f);
                ++counts[2];
            }
        }
    CHECK(counts[0] > 20);
    CHECK(counts[2] > 200);
    // The other order: the label rule first, so the object is green.
    auto swapped = loadYaml(kScene +
                            "  look:\n    type: shader.rules\n    base: base.color\n    x2u: cat.x2u\n    labels: arc.labels\n"
                            "    rules:\n      - {label: 1, color: [0, 1, 0, 1]}\n      - {object: 1, color: [1, 0, 0, 1]}\n" +
                            sliceOf("look.color"));
    const auto other = swapped->evaluateAs<FrameSource>("view");
    const Frame second = other->render(r);
    int green = 0;
    for (int y = 1; y < r.size.y; y += 2)
        for (int x = 1; x < r.size.x; x += 2) {
            const glm::dvec3 world = *other->worldAt({x + 0.5, y + 0.5}, r.size);
            const Catalog::Sample s = catalog->at(world);
            if (s.object != 1 || s.t > 0.8f) continue;
            CHECK(pixel(second, x, y).g > 0.9f);
            ++green;
        }
    CHECK(green == counts[0]);
}

TEST_CASE("nodes/shader.rules: a model-mapped texture follows the object's coordinates, a world one the world's")
{
    // A texture whose red is p (clamped ramp): model-mapped it reads u; world-mapped with
    // scale 0.01 it reads x / 100.
    TempDir dir;
    Geometry g;
    g.size = {32, 2, 2};
    writeVolumeFile(dir / "ramp.nrrd", g, ScalarType::U8, [](int i, int, int) { return (i + 0.5) / 32.0 * 255.0; });
    const std::string ramp = "  ramp: {type: texture.file, file: " + (dir / "ramp.nrrd").string() + ", wrap: clamp}\n";
    auto model = loadYaml(kScene + ramp + "  look: {type: shader.rules, base: base.color, x2u: cat.x2u, rules: [{object: 1, texture: ramp, mapping: model}]}\n" +
                          sliceOf("look.color"));
    auto world = loadYaml(kScene + ramp + "  look: {type: shader.rules, base: base.color, x2u: cat.x2u,"
                                          " rules: [{object: 1, texture: ramp, transform: {scale: 0.01, translate: [0.5, 0, 0]}}]}\n" +
                          sliceOf("look.color"));
    const auto catalog = model->evaluateAs<Catalog>("cat");
    FrameRequest r;
    r.size = {96, 96};
    const auto ms = model->evaluateAs<FrameSource>("view"), ws = world->evaluateAs<FrameSource>("view");
    const Frame mf = ms->render(r), wf = ws->render(r);
    int compared = 0;
    for (int y = 1; y < r.size.y; y += 2)
        for (int x = 1; x < r.size.x; x += 2) {
            const glm::dvec3 at = *ms->worldAt({x + 0.5, y + 0.5}, r.size);
            const Catalog::Sample s = catalog->at(at);
            if (s.object != 1 || s.t > 0.7f) continue;
            CAPTURE(x);
            CAPTURE(y);
            CHECK(pixel(mf, x, y).r == doctest::Approx(s.u).epsilon(0.08));
            CHECK(pixel(wf, x, y).r == doctest::Approx(std::clamp(0.5 + 0.01 * at.x, 1.0 / 64, 63.0 / 64)).epsilon(0.03));
            ++compared;
        }
    CHECK(compared > 20);
}

TEST_CASE("nodes/shader.rules: rules that cannot hold are errors at their lines")
{
    const std::string head = kScene + "  fib: {type: texture.procedural, size: 8}\n  look:\n    type: shader.rules\n    base: base.color\n";
    // A rule on an object without the catalog's x2u.
    SceneError e = expectSceneError(head + "    rules:\n      - {object: 1, texture: fib}\n" + sliceOf("look.color"));
    CHECK(e.nodeId() == "look");
    CHECK(e.line() == 12);
    // Model mapping on a label.
    e = expectSceneError(head + "    labels: arc.labels\n    rules:\n      - {label: 1, texture: fib, mapping: model}\n" + sliceOf("look.color"));
    CHECK(e.line() == 13);
    CHECK(e.message().find("model mapping") != std::string::npos);
    // Neither a texture nor a colour; and both an object and a label (the schema).
    e = expectSceneError(head + "    x2u: cat.x2u\n    rules:\n      - {object: 1}\n" + sliceOf("look.color"));
    CHECK(e.line() == 13);
    e = expectSceneError(head + "    x2u: cat.x2u\n    labels: arc.labels\n    rules:\n      - {object: 1, label: 1, color: [1, 0, 0, 1]}\n" + sliceOf("look.color"));
    CHECK(e.line() == 14);
    // A texture that is not a texture.
    e = expectSceneError(head + "    x2u: cat.x2u\n    rules:\n      - {object: 1, texture: arc.labels}\n" + sliceOf("look.color"));
    CHECK(e.line() == 13);
    CHECK(e.message().find("texture3d") != std::string::npos);
}

TEST_CASE("nodes/shader.rules: the rules' textures packed into one keep their own sizes and wrap modes")
{
    // Two textures of different sizes, the first on a label no voxel has; a world-mapped rule on
    // the phantom's label reads the second as solid_texture reads it, across period faces.
    TempDir dir;
    auto write = [&](const std::string& name, glm::ivec3 size, int salt) {
        Geometry g;
        g.size = size;
        writeVolumeFile(dir / name, g, ScalarType::U8, [&](int i, int j, int k) { return ((i * 7 + j * 13 + k * 29 + salt) % 17) * 15.0; });
    };
    write("a.nrrd", {5, 3, 7}, 3);
    write("b.nrrd", {8, 6, 4}, 0);
    for (const std::string wrap : {"repeat", "mirror", "clamp"}) {
        CAPTURE(wrap);
        const std::string textures = "  a: {type: texture.file, file: " + (dir / "a.nrrd").string() + "}\n"
                                     "  b: {type: texture.file, file: " + (dir / "b.nrrd").string() + ", wrap: " + wrap + "}\n";
        const std::string transform = "{scale: 0.07, rotate: [10, 0, 25], translate: [0.3, -0.2, 0.1]}";
        auto rules = loadYaml(kScene + textures + "  look: {type: shader.rules, base: base.color, labels: arc.labels, rules: ["
                              "{label: 9, texture: a}, {label: 1, texture: b, transform: " + transform + "}]}\n" + sliceOf("look.color"));
        auto solid = loadYaml(kScene + textures + "  look: {type: shader.fragment, file: " + fragmentFile("solid_texture") +
                              ", inputs: {color: base.color, solid: b}, params: {transform: " + transform + "}}\n" + sliceOf("look.textured"));
        const auto labels = rules->evaluateAs<Labels>("arc.labels");
        const auto rs = rules->evaluateAs<FrameSource>("view");
        FrameRequest r;
        r.size = {96, 96};
        const Frame a = rs->render(r), b = solid->evaluateAs<FrameSource>("view")->render(r);
        int compared = 0, differ = 0;
        for (int y = 0; y < r.size.y; ++y)
            for (int x = 0; x < r.size.x; ++x) {
                const glm::dvec3 at = *rs->worldAt({x + 0.5, y + 0.5}, r.size);
                // Inside the label, a voxel away from its edge (the label is read at the nearest voxel).
                bool deep = true;
                for (int d = 0; d < 6; ++d) {
                    glm::dvec3 o(0.0);
                    o[d / 2] = d % 2 ? 1.5 : -1.5;
                    deep = deep && labels->sampleNearest(at + o) == 1;
                }
                if (!deep) continue;
                ++compared;
                differ += glm::length(glm::vec3(pixel(a, x, y)) - glm::vec3(pixel(b, x, y))) > 0.01f;
            }
        CAPTURE(compared);
        CHECK(compared > 300);
        CHECK(differ == 0);
    }
}

TEST_CASE("nodes/shader.rules: a source rule reads another image through its own catalog (model to model)")
{
    // The ellipsoid slab as target; a smooth ramp as the source image. Read through the same
    // catalog, the source shows what lies at the same point (u2x(x2u(x)) = x); read through a
    // catalog moved by d, from a source image moved by d, it shows the same again.
    const std::string slab = "mgr: 1\nnodes:\n"
                             "  ell: {type: image.phantom, kind: ellipsoid, size: [64, 48, 32], spacing: [1, 1, 1], ellipsoid: {radii: [24, 16, 8], value: 1000}}\n"
                             "  slab: {type: shape.medial, fit: {labels: ell.labels, kind: slab, grid: [8, 5]}}\n"
                             "  cat: {type: catalog.scene, shapes: [slab], reference: ell.labels}\n"
                             "  moved: {type: catalog.scene, shapes: [slab], reference: ell.labels, transform: {translate: [6, -4, 3]}}\n"
                             "  base: {type: shader.fragment, source: \"/*--- mgr-fragment\\nname: blue\\nstage: classify\\noutputs:\\n  color: {type: vec4}\\n---*/\\n"
                             "void mgr_blue(out vec4 color) { color = vec4(0.0, 0.0, 1.0, 1.0); }\\n\"}\n";
    TempDir dir;
    const glm::dvec3 d(6, -4, 3);
    auto ramp = [](glm::dvec3 x) { return 10.0 * x.x + 6.0 * x.y + 4.0 * x.z; };
    const auto geometry = loadYaml(slab)->evaluateAs<Volume>("ell.intensity")->geometry;
    Geometry wide = geometry;  // room for the moved image
    wide.size += glm::ivec3(16);
    wide.origin -= glm::dvec3(8);
    writeVolumeFile(dir / "ramp.nrrd", wide, ScalarType::F32, [&](int i, int j, int k) { return ramp(wide.indexToWorld({i, j, k})); });
    writeVolumeFile(dir / "ramp_moved.nrrd", wide, ScalarType::F32, [&](int i, int j, int k) { return ramp(wide.indexToWorld({i, j, k}) - d); });
    auto scene = [&](const std::string& catalog, const std::string& file) {
        return loadYaml(slab + "  src: {type: image.volume, file: " + (dir / file).string() + "}\n"
                        "  look: {type: shader.rules, base: base.color, x2u: cat, rules: [{object: 1, source: {catalog: " + catalog +
                        ", volume: src, window: {center: 0, width: 800}}}]}\n" + "  view: {type: compositor.slice_view, volume: ell.intensity, orientation: axial, color: look.color}\n");
    };
    auto same = scene("cat", "ramp.nrrd");
    auto moved = scene("moved", "ramp_moved.nrrd");
    const auto catalog = same->evaluateAs<Catalog>("cat");
    const auto view = same->evaluateAs<FrameSource>("view");
    FrameRequest r;
    r.size = {96, 96};
    const Frame a = view->render(r), b = moved->evaluateAs<FrameSource>("view")->render(r);
    // Next to the slab's rim the interpolated x2u mixes the top's s with the bottom's and reads
    // t near 0 (the crest seam the seed admits, Fig. 93): a few pixels there show the medial
    // point's value. Everywhere else the source is read at the same point.
    int compared = 0, agree = 0;
    for (int y = 1; y < r.size.y; y += 2)
        for (int x = 1; x < r.size.x; x += 2) {
            const glm::dvec3 at = *view->worldAt({x + 0.5, y + 0.5}, r.size);
            const Catalog::Sample s = catalog->at(at);
            if (s.object != 1 || s.t > 0.7f || s.v < 0.05f || s.v > 0.95f || s.u < 0.05f || s.u > 0.95f) continue;  // off the edges and v's seam
            CAPTURE(x);
            CAPTURE(y);
            const double expected = std::clamp(ramp(at) / 800.0 + 0.5, 0.0, 1.0);
            agree += std::abs(pixel(a, x, y).r - expected) < 0.02;
            CHECK(pixel(a, x, y).b == doctest::Approx(pixel(a, x, y).r).epsilon(1e-3));  // grey
            CHECK(pixel(b, x, y).r == doctest::Approx(pixel(a, x, y).r).epsilon(0.01).scale(1.0));
            ++compared;
        }
    CAPTURE(compared);
    CAPTURE(agree);
    CHECK(compared > 100);
    CHECK(agree >= 0.97 * compared);
    // The source catalog must hold the object it is read through.
    const SceneError e = expectSceneError(slab + "  src: {type: image.volume, file: " + (dir / "ramp.nrrd").string() + "}\n"
                                          "  look:\n    type: shader.rules\n    base: base.color\n    x2u: cat\n    rules:\n"
                                          "      - object: 1\n        source: {catalog: cat, object: 3, volume: src, window: {center: 0, width: 800}}\n" +
                                          "  view: {type: compositor.slice_view, volume: ell.intensity, orientation: axial, color: look.color}\n");
    CHECK(e.nodeId() == "look");
    CHECK(std::string(e.what()).find("no object 3") != std::string::npos);
}

TEST_CASE("nodes/shader.rules: colour transfer from an RGB source, tinted, and the topology and target checks")
{
    // An RGB atlas (u8, three components) read through the slab's own catalog shows, per
    // channel, its colour at the sample's own point, times the tint.
    TempDir dir;
    const auto geometry = loadYaml(kSlabScene)->evaluateAs<Volume>("ell.intensity")->geometry;
    auto channel = [](glm::dvec3 x, int ch) { return ch == 0 ? 128.0 + 4.0 * x.x : ch == 1 ? 128.0 + 6.0 * x.y : 200.0; };
    Volume rgb = Volume::allocate(geometry, ScalarType::U8, 3);
    for (int k = 0; k < geometry.size.z; ++k)
        for (int j = 0; j < geometry.size.y; ++j)
            for (int i = 0; i < geometry.size.x; ++i)
                for (int ch = 0; ch < 3; ++ch)
                    rgb.as<std::uint8_t>()[3 * rgb.index(i, j, k) + ch] =
                        static_cast<std::uint8_t>(std::clamp(std::lround(channel(geometry.indexToWorld({i, j, k}), ch)), 0L, 255L));
    writeVolume(rgb, dir / "atlas.nrrd");
    const std::string scene = kSlabScene + "  atlas: {type: image.volume, file: " + (dir / "atlas.nrrd").string() + "}\n"
                              "  base: {type: shader.fragment, source: \"/*--- mgr-fragment\\nname: blue\\nstage: classify\\noutputs:\\n  color: {type: vec4}\\n---*/\\n"
                              "void mgr_blue(out vec4 color) { color = vec4(0.0, 0.0, 1.0, 1.0); }\\n\"}\n";
    auto f = loadYaml(scene + "  look: {type: shader.rules, base: base.color, x2u: cat, rules: [{object: 1, source: {catalog: cat, volume: atlas,"
                              " window: {center: 127.5, width: 255}, tint: [1, 0.5, 1]}}]}\n"
                              "  view: {type: compositor.slice_view, volume: ell.intensity, orientation: axial, color: look.color}\n");
    const auto catalog = f->evaluateAs<Catalog>("cat");
    const auto view = f->evaluateAs<FrameSource>("view");
    FrameRequest r;
    r.size = {96, 96};
    const Frame a = view->render(r);
    int compared = 0, agree = 0;
    for (int y = 1; y < r.size.y; y += 2)
        for (int x = 1; x < r.size.x; x += 2) {
            const glm::dvec3 at = *view->worldAt({x + 0.5, y + 0.5}, r.size);
            const Catalog::Sample s = catalog->at(at);
            if (s.object != 1 || s.t > 0.7f || s.v < 0.05f || s.v > 0.95f || s.u < 0.05f || s.u > 0.95f) continue;
            const glm::vec4 c = pixel(a, x, y);
            const glm::dvec3 expected(channel(at, 0) / 255.0, 0.5 * channel(at, 1) / 255.0, channel(at, 2) / 255.0);
            agree += std::abs(c.r - expected.r) < 0.02 && std::abs(c.g - expected.g) < 0.02 && std::abs(c.b - expected.b) < 0.02;
            ++compared;
        }
    CAPTURE(compared);
    CAPTURE(agree);
    CHECK(compared > 100);
    CHECK(agree >= 0.97 * compared);
    // A slab's (u, v, t) read through a tube: refused at the rule, naming both kinds.
    const std::string tube = "  bar: {type: image.phantom, kind: ellipsoid, size: [64, 48, 32], spacing: [1, 1, 1], ellipsoid: {radii: [24, 6, 6], value: 1000}}\n"
                             "  rod: {type: shape.medial, fit: {labels: bar.labels, kind: tube, grid: [8, 1], spokes: 8}}\n"
                             "  rods: {type: catalog.scene, shapes: [rod], reference: bar.labels}\n";
    const SceneError e = expectSceneError(scene + tube + "  look:\n    type: shader.rules\n    base: base.color\n    x2u: cat\n    rules:\n"
                                                         "      - object: 1\n        source: {catalog: rods, volume: atlas}\n"
                                                         "  view: {type: compositor.slice_view, volume: ell.intensity, orientation: axial, color: look.color}\n");
    CHECK(e.nodeId() == "look");
    CHECK(e.line() == 17);
    CAPTURE(std::string(e.what()));
    CHECK(std::string(e.what()).find("is a slab and the source's object 1 ('ellipsoid') a tube") != std::string::npos);
    // The target's kinds are known only from the catalog itself, not from its x2u.
    const SceneError g = expectSceneError(scene + "  look:\n    type: shader.rules\n    base: base.color\n    x2u: cat.x2u\n    rules:\n"
                                                  "      - object: 1\n        source: {catalog: cat, volume: atlas}\n"
                                                  "  view: {type: compositor.slice_view, volume: ell.intensity, orientation: axial, color: look.color}\n");
    CHECK(std::string(g.what()).find("give x2u the target catalog itself ('cat'") != std::string::npos);
}

TEST_CASE("nodes/shader.rules: an image rule swaps in another volume inside a label, windowed and tinted (Program 28)")
{
    // Inside the tube's label, another volume (a ramp) at the same point, tinted red; the
    // base (blue) outside it.
    TempDir dir;
    const auto geometry = loadYaml(kScene)->evaluateAs<Volume>("arc.intensity")->geometry;
    auto ramp = [](glm::dvec3 x) { return 300.0 + 5.0 * x.x - 3.0 * x.z; };
    writeVolumeFile(dir / "mr.nrrd", geometry, ScalarType::F32, [&](int i, int j, int k) { return ramp(geometry.indexToWorld({i, j, k})); });
    auto f = loadYaml(kScene + "  mr: {type: image.volume, file: " + (dir / "mr.nrrd").string() + "}\n"
                      "  look: {type: shader.rules, base: base.color, labels: arc.labels, rules: [{label: 1, image: {volume: mr, window: {center: 300, width: 600}, tint: [1, 0.4, 0.4]}}]}\n" +
                      sliceOf("look.color"));
    const auto labels = f->evaluateAs<Labels>("arc.labels");
    const auto view = f->evaluateAs<FrameSource>("view");
    FrameRequest r;
    r.size = {96, 96};
    const Frame a = view->render(r);
    int inside = 0, outside = 0, right = 0;
    for (int y = 1; y < r.size.y; y += 2)
        for (int x = 1; x < r.size.x; x += 2) {
            const glm::dvec3 at = *view->worldAt({x + 0.5, y + 0.5}, r.size);
            const glm::vec4 c = pixel(a, x, y);
            const double label = labels->sampleNearest(at);  // NaN outside the grid
            bool deep = !std::isnan(label);  // a voxel away from the label's edge (labels are read at the nearest voxel)
            for (int d = 0; d < 6; ++d) {
                glm::dvec3 o(0.0);
                o[d / 2] = d % 2 ? 1.5 : -1.5;
                deep = deep && labels->sampleNearest(at + o) == label;
            }
            if (!deep) continue;
            if (label == 1.0) {
                const double grey = std::clamp((ramp(at) - 300.0) / 600.0 + 0.5, 0.0, 1.0);
                right += std::abs(c.r - grey) < 0.01 && std::abs(c.g - 0.4 * grey) < 0.01 && std::abs(c.b - 0.4 * grey) < 0.01;
                ++inside;
            } else {
                CHECK(c.b == doctest::Approx(1.0));
                CHECK(c.r == doctest::Approx(0.0));
                ++outside;
            }
        }
    CAPTURE(inside);
    CHECK(inside > 50);
    CHECK(outside > 200);
    CHECK(right == inside);
}

TEST_CASE("nodes/shader.rules: surface_color applies the same rules to a surface, read just inside it")
{
    // The slab's own boundary mesh: every point lies on the object's edge, and one voxel
    // inside it is the object. An object rule paints it red; a label rule on another label
    // never holds; a world texture reads as surface_solid_texture reads it.
    TempDir dir;
    Geometry g;
    g.size = {16, 16, 16};
    writeVolumeFile(dir / "hash.nrrd", g, ScalarType::U8, [](int i, int j, int k) { return ((i * 7 + j * 13 + k * 29) % 17) * 15.0; });
    const std::string surface = "  paper: {type: shader.fragment, file: " + fragmentFile("surface_color") + ", params: {rgba: [0, 0, 1, 1]}}\n"
                                "  hash: {type: texture.file, file: " + (dir / "hash.nrrd").string() + "}\n"
                                "  base: {type: shader.fragment, source: \"/*--- mgr-fragment\\nname: blue\\nstage: classify\\noutputs:\\n  color: {type: vec4}\\n---*/\\n"
                                "void mgr_blue(out vec4 color) { color = vec4(0.0, 0.0, 1.0, 1.0); }\\n\"}\n";
    auto render = [&](const std::string& rules, const std::string& color) {
        auto f = loadYaml(kSlabScene + surface +
                          "  look: {type: shader.rules, base: base.color, surface_base: paper.color, x2u: cat.x2u, labels: ell.labels, rules: " + rules + "}\n"
                          "  solid: {type: shader.fragment, file: " + fragmentFile("surface_solid_texture") + ", inputs: {color: paper.color, solid: hash}, params: {transform: {scale: 0.07}}}\n"
                          "  skin: {type: shader.surface, mesh: slab.surface, color: " + color + "}\n"
                          "  view: {type: compositor.surface, surfaces: [skin]}\n");
        FrameRequest r;
        r.size = {64, 64};
        r.background = {0, 0, 0, 0};
        r.camera.target = glm::dvec3(0.0);
        r.camera.distance = 120.0;
        r.camera.elevation = 40.0;
        return renderView(*f, "view", r);
    };
    const Frame red = render("[{label: 7, color: [0, 1, 0, 1]}, {object: 1, color: [1, 0, 0, 1]}]", "look.surface_color");
    const Frame world = render("[{object: 1, texture: hash, transform: {scale: 0.07}}]", "look.surface_color");
    const Frame solid = render("[{object: 1, color: [1, 0, 0, 1]}]", "solid.textured");
    int covered = 0, painted = 0, same = 0;
    for (size_t i = 0; i < red.rgba.size(); i += 4) {
        if (red.rgba[i + 3] < 0.5f) continue;
        ++covered;
        painted += red.rgba[i] > 0.9f && red.rgba[i + 1] < 0.1f && red.rgba[i + 2] < 0.1f;
        same += std::abs(world.rgba[i] - solid.rgba[i]) < 0.01f && std::abs(world.rgba[i + 2] - solid.rgba[i + 2]) < 0.01f;
    }
    CAPTURE(covered);
    CAPTURE(painted);
    CAPTURE(same);
    CHECK(covered > 500);
    CHECK(painted >= 0.98 * covered);
    CHECK(same >= 0.98 * covered);
}

TEST_CASE("nodes/shader.rules: on surfaces a source rule reads (u, v, t) from the mesh or from the catalog, alike")
{
    // The slab's boundary mesh carries its (u, v, t); a ramp read through the slab's own
    // catalog shows the ramp at the surface either way: from the mesh's coordinates (the
    // seed's surface-only transfer) at the point itself, from x2u one voxel inside it.
    TempDir dir;
    const auto geometry = loadYaml(kSlabScene)->evaluateAs<Volume>("ell.intensity")->geometry;
    auto ramp = [](glm::dvec3 x) { return 10.0 * x.x + 6.0 * x.y + 4.0 * x.z; };
    writeVolumeFile(dir / "ramp.nrrd", geometry, ScalarType::F32, [&](int i, int j, int k) { return ramp(geometry.indexToWorld({i, j, k})); });
    auto render = [&](const std::string& coordinates) {
        auto f = loadYaml(kSlabScene + "  src: {type: image.volume, file: " + (dir / "ramp.nrrd").string() + "}\n"
                          "  paper: {type: shader.fragment, file: " + fragmentFile("surface_color") + ", params: {rgba: [0, 0, 1, 1]}}\n"
                          "  look: {type: shader.rules, base: paper.color, surface_base: paper.color, x2u: cat, rules: [{object: 1, source: {catalog: cat, volume: src,"
                          " window: {center: 0, width: 800}, coordinates: " + coordinates + "}}]}\n"
                          "  skin: {type: shader.surface, mesh: slab.surface, color: look.surface_color}\n"
                          "  view: {type: compositor.surface, surfaces: [skin]}\n");
        FrameRequest r;
        r.size = {64, 64};
        r.background = {0, 0, 0, 0};
        r.camera.target = glm::dvec3(0.0);
        r.camera.distance = 120.0;
        r.camera.elevation = 40.0;
        return renderView(*f, "view", r);
    };
    const Frame mesh = render("mesh"), catalog = render("catalog");
    int covered = 0, grey = 0, agree = 0;
    float lo = 1, hi = 0;
    for (size_t i = 0; i < mesh.rgba.size(); i += 4) {
        if (mesh.rgba[i + 3] < 0.5f) continue;
        ++covered;
        grey += std::abs(mesh.rgba[i] - mesh.rgba[i + 2]) < 0.01f;  // the source, not the blue paper
        agree += std::abs(mesh.rgba[i] - catalog.rgba[i]) < 0.04f;
        lo = std::min(lo, mesh.rgba[i]), hi = std::max(hi, mesh.rgba[i]);
    }
    CAPTURE(covered);
    CAPTURE(grey);
    CAPTURE(agree);
    CHECK(covered > 500);
    CHECK(grey >= 0.98 * covered);
    CHECK(agree >= 0.95 * covered);
    CHECK(hi - lo > 0.3f);  // the ramp, not one grey
    // Mesh coordinates exist only on surfaces.
    const SceneError e = expectSceneError(kSlabScene + "  src: {type: image.volume, file: " + (dir / "ramp.nrrd").string() + "}\n"
                                          "  paper: {type: shader.fragment, file: " + fragmentFile("surface_color") + "}\n"
                                          "  look: {type: shader.rules, base: paper.color, x2u: cat, rules: [{object: 1, source: {catalog: cat, volume: src, coordinates: mesh}}]}\n");
    CHECK(std::string(e.what()).find("mesh coordinates are read on surfaces") != std::string::npos);
}

namespace {
// The pelvis phantom ray cast faint, with rules on the bladder (a colour), the prostate (a
// world texture) and the rectum (a translucent colour).
std::string pelvisRules(const std::string& viewExtra, const std::string& phantomExtra = "")
{
    return "mgr: 1\nnodes:\n"
           "  p: {type: image.phantom, kind: pelvis" + phantomExtra + "}\n"
           "  v: {type: shader.fragment, file: " + fragmentFile("sample") + ", inputs: {volume: p.intensity}}\n"
           "  w: {type: shader.fragment, file: " + fragmentFile("window") + ", inputs: {value: v.value}, params: {center: 0, width: 2000}}\n"
           "  g: {type: shader.fragment, file: " + fragmentFile("grayscale") + ", inputs: {level: w.windowed}, params: {opacity: 0.01}}\n"
           "  bands: {type: texture.procedural, kind: bands, cells: 3, colors: [[0.2, 0.1, 0, 1], [1, 0.8, 0.3, 1]]}\n"
           "  look:\n    type: shader.rules\n    base: g.color\n    labels: p.labels\n    rules:\n"
           "      - {label: 3, color: [1, 0, 0, 1], opacity: 0.05}\n      - {label: 4, texture: bands, transform: {scale: 0.1}, opacity: 0.5}\n"
           "      - {label: 5, color: [0, 1, 0, 1], opacity: 0.2}\n"
           "  view: {type: compositor.raycast, volume: p.intensity, color: look.color" + viewExtra + "}\n"
           "  bare: {type: compositor.raycast, volume: p.intensity, color: g.color}\n";
}
}  // namespace

TEST_CASE("nodes/shader.rules: a ray caster runs the rules only where rays cross their regions' boxes, with the same picture")
{
    auto bounded = loadYaml(pelvisRules(""));
    auto everywhere = loadYaml(pelvisRules(", regions: off"));
    CHECK(bounded->evaluate("view")->describe().find("3 region boxes") != std::string::npos);
    CHECK(everywhere->evaluate("view")->describe().find("region boxes") == std::string::npos);
    // Seen from outside, obliquely, and from inside the bladder's box (the camera in a region).
    const auto labels = bounded->evaluateAs<Labels>("p.labels");
    glm::dvec3 bladder(0.0);
    size_t voxels = 0;
    const glm::ivec3 n = labels->geometry.size;
    for (int k = 0; k < n.z; ++k)
        for (int j = 0; j < n.y; ++j)
            for (int i = 0; i < n.x; ++i)
                if (labels->at(labels->index(i, j, k)) == 3) bladder += labels->geometry.indexToWorld({i, j, k}), ++voxels;
    REQUIRE(voxels > 0);
    bladder /= static_cast<double>(voxels);
    std::vector<Camera> cameras(3);
    cameras[1].azimuth = 60, cameras[1].elevation = 30;
    cameras[2].pose = ViewPose{bladder, {0, 1, 0}, {0, 0, 1}};
    for (const Camera& camera : cameras) {
        FrameRequest r;
        r.size = {64, 64};
        r.camera = camera;
        const Frame a = renderView(*bounded, "view", r), b = renderView(*everywhere, "view", r);
        const Frame bare = renderView(*bounded, "bare", r);
        double most = 0, fromBare = 0;
        for (size_t i = 0; i < a.rgba.size(); ++i) {
            most = std::max(most, double(std::abs(a.rgba[i] - b.rgba[i])));
            fromBare = std::max(fromBare, double(std::abs(a.rgba[i] - bare.rgba[i])));
        }
        CHECK(most == 0.0);      // the same samples, the same sums
        CAPTURE(camera.azimuth);
        CHECK(fromBare > 0.1);   // and the rules show
    }
}
