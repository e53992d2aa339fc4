#include <doctest/doctest.h>

#include "runtime/io/image2d_io.h"
#include "runtime/model/camera.h"
#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {

// A float photo whose red is p and green q at every texel centre, so that a bilinear read at
// (p, q) gives (p, q) back: the GPU's photo coordinates made visible.
void writeRamp(const std::filesystem::path& file, int w, int h)
{
    Image2D image;
    image.width = w, image.height = h, image.channels = 4, image.scalar = ScalarType::F32;
    image.data.resize(sizeof(float) * 4 * w * h);
    auto* v = reinterpret_cast<float*>(image.data.data());
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float* t = v + 4 * (y * w + x);
            t[0] = (x + 0.5f) / w, t[1] = (y + 0.5f) / h, t[2] = 0.0f, t[3] = 1.0f;
        }
    writeImage2D(image, file);
}

void writeSolid(const std::filesystem::path& file, glm::vec3 rgb, int w = 4, int h = 4)
{
    Image2D image;
    image.width = w, image.height = h, image.channels = 3, image.scalar = ScalarType::U8;
    for (int i = 0; i < w * h; ++i)
        for (int c = 0; c < 3; ++c) image.data.push_back(static_cast<std::byte>(static_cast<int>(rgb[c] * 255.0f + 0.5f)));
    writeImage2D(image, file);
}

// Fixtures: a 64 mm cube of labels (1 where x < 10 mm, else 0), an intensity volume (100
// where x < 10, a ramp beyond), photos, and constant base and gradient fragments.
struct Photos {
    TempDir dir;
    Photos()
    {
        Geometry g;
        g.size = {16, 16, 16};
        g.spacing = {4, 4, 4};
        g.origin = {-30, -30, -30};
        writeVolumeFile(dir / "labels.nrrd", g, ScalarType::U8, [](int i, int, int) { return -30 + 4 * i < 10 ? 1 : 0; });
        writeVolumeFile(dir / "ct.nrrd", g, ScalarType::F32, [](int i, int, int) { return -30 + 4 * i < 10 ? 100 : 100 + 50 * (i - 9); });
        writeRamp(dir / "ramp.exr", 64, 32);
        writeSolid(dir / "red.png", {1, 0, 0});
        writeSolid(dir / "green.png", {0, 1, 0});
        writeSolid(dir / "blue.png", {0, 0, 1});
        Image2D grey;  // one channel
        grey.width = grey.height = 2, grey.channels = 1, grey.scalar = ScalarType::U8;
        grey.data.assign(4, std::byte{51});
        writeImage2D(grey, dir / "grey.png");
    }
    std::string scene(const std::string& nodes, glm::vec3 gradient) const
    {
        const std::string support = std::string(MGR_TEST_DIR) + "/support/fragments/";
        std::ostringstream g;
        g << "[" << gradient.x << ", " << gradient.y << ", " << gradient.z << "]";
        return "mgr: 1\nnodes:\n"
               "  tissue: {type: image.labels, file: labels.nrrd}\n"
               "  ct: {type: image.volume, file: ct.nrrd}\n"
               "  ramp: {type: image.2d, file: ramp.exr}\n"
               "  red: {type: image.2d, file: red.png}\n"
               "  green: {type: image.2d, file: green.png}\n"
               "  blue: {type: image.2d, file: blue.png}\n"
               "  grey: {type: image.2d, file: grey.png}\n"
               "  base: {type: shader.fragment, file: " + support + "constant_vec4.glsl, params: {value: [0.2, 0.3, 0.4, 0.05]}}\n"
               "  grad: {type: shader.fragment, file: " + support + "constant_vec3.glsl, params: {value: " + g.str() + "}}\n"
               "  front: {type: camera.planar, size: [64, 32], focal: [300, 300], position: [0, -500, 0], look_at: [0, 0, 0]}\n"
               "  side: {type: camera.planar, size: [64, 32], focal: [300, 300], position: [-500, 0, 0], look_at: [0, 0, 0]}\n"
               "  wrap: {type: camera.cylinder, origin: [0, 0, 0], kappa: 0.01, phi: 0.3}\n" + nodes;
    }
    SceneError error(const std::string& nodes, glm::vec3 gradient) const
    {
        writeText(dir / "bad.yaml", scene(nodes, gradient));
        return expectSceneErrorInFile(dir / "bad.yaml");
    }
    std::unique_ptr<SceneFixture> load(const std::string& nodes, glm::vec3 gradient) const
    {
        writeText(dir / "scene.yaml", scene(nodes, gradient));
        return loadFile(dir / "scene.yaml");
    }
};

glm::vec4 probeAt(SceneFixture& s, const std::string& node, glm::vec3 at)
{
    ProbeCase c;
    c.position = at;
    return runFragmentValue(s.evaluateAs<FragmentValue>(node + ".color"), "color", c);
}

std::string photoNode(const std::string& photos, const std::string& extra = "")
{
    return "  look:\n    type: shader.photo\n    base: base.out_value\n    gradient: grad.out_value\n    labels: tissue\n    label: 1\n" + extra +
           "    photos:\n" + photos;
}

const glm::vec3 kPoints[] = {{-15, 0, 5}, {-5, 10, -12}, {0, -20, 8}, {5, 5, 5}, {-25, -3, -20}};

}  // namespace

TEST_CASE("nodes/shader.photo: the GPU's photo coordinates are the CPU camera's, planar and cylinder")
{
    Photos f;
    // The gradient along the front camera's view: the outward normal faces it.
    auto s = f.load(photoNode("      - {image: ramp, camera: front}\n"), {0, 1, 0});
    const auto front = s->evaluateAs<PhotoCamera>("front");
    int seen = 0;
    for (const glm::vec3& x : kPoints) {
        CAPTURE(x.x);
        CAPTURE(x.z);
        const glm::dvec2 pq = front->project(glm::dvec3(x));
        REQUIRE(front->sees(glm::dvec3(x)));
        const glm::vec4 out = probeAt(*s, "look", x);
        CHECK(out.r == doctest::Approx(pq.x).epsilon(1e-3));
        CHECK(out.g == doctest::Approx(pq.y).epsilon(1e-3));
        CHECK(out.a == doctest::Approx(0.05f));  // the base's opacity
        ++seen;
    }
    CHECK(seen == 5);
    // The cylinder, alone, whatever the gradient: away from its seam and its top and bottom rows.
    auto c = f.load(photoNode("      - {image: ramp, camera: wrap}\n"), {0, 0, 1});
    const auto wrap = c->evaluateAs<PhotoCamera>("wrap");
    for (const glm::vec3& x : kPoints) {
        const glm::dvec2 pq = wrap->project(glm::dvec3(x));
        CAPTURE(pq.x);
        if (pq.x < 0.02 || pq.x > 0.98) continue;
        const glm::vec4 out = probeAt(*c, "look", x);
        CHECK(out.r == doctest::Approx(pq.x).epsilon(1e-3));
        CHECK(out.g == doctest::Approx(pq.y).epsilon(1e-3));
    }
}

TEST_CASE("nodes/shader.photo: the region holds a label's samples and only them, and outside a photo's frame the base stays")
{
    Photos f;
    auto s = f.load(photoNode("      - {image: red, camera: front}\n"), {0, 1, 0});
    const glm::vec4 inside = probeAt(*s, "look", {0, 0, 0}), outside = probeAt(*s, "look", {20, 0, 0});
    CHECK(inside.r == doctest::Approx(1.0f));
    CHECK(inside.b == doctest::Approx(0.0f));
    CHECK(outside.r == doctest::Approx(0.2f));  // label 0: the base
    CHECK(outside.b == doctest::Approx(0.4f));
    // Label 1 but above the front photo's frame (it spans z = +-26.7 mm at a depth of 500 mm).
    CHECK(probeAt(*s, "look", {-20, 0, 29}).r == doctest::Approx(0.2f));
    // A grey photo is grey, not red (GL would read one channel as red).
    auto grey = f.load(photoNode("      - {image: grey, camera: front}\n"), {0, 1, 0});
    const glm::vec4 g = probeAt(*grey, "look", {0, 0, 0});
    CHECK(g.r == doctest::Approx(0.2f));
    CHECK(g.g == doctest::Approx(0.2f));
    CHECK(g.b == doctest::Approx(0.2f));
    // amount mixes with the base; opacity replaces its alpha.
    auto half = f.load(photoNode("      - {image: red, camera: front}\n", "    amount: 0.5\n    opacity: 0.7\n"), {0, 1, 0});
    const glm::vec4 mixed = probeAt(*half, "look", {0, 0, 0});
    CHECK(mixed.r == doctest::Approx(0.6f));
    CHECK(mixed.b == doctest::Approx(0.2f));
    CHECK(mixed.a == doctest::Approx(0.7f));
}

TEST_CASE("nodes/shader.photo: the implicit region is an intensity range with a strong enough gradient")
{
    Photos f;
    const std::string node = "  look:\n    type: shader.photo\n    base: base.out_value\n    gradient: grad.out_value\n"
                             "    threshold: {volume: ct, range: [50, 150], gradient_min: 5}\n    photos:\n      - {image: red, camera: front}\n";
    auto strong = f.load(node, {0, 10, 0});
    CHECK(probeAt(*strong, "look", {0, 0, 0}).r == doctest::Approx(1.0f));     // 100 HU, |g| = 10
    CHECK(probeAt(*strong, "look", {26, 0, 0}).r == doctest::Approx(0.2f));    // 350: out of range
    auto weak = f.load(node, {0, 2, 0});
    CHECK(probeAt(*weak, "look", {0, 0, 0}).r == doctest::Approx(0.2f));       // |g| = 2 < 5
}

TEST_CASE("nodes/shader.photo: weights are max(0, n . v) normalised to sum 1, best is their argmax, back-facing cameras weigh 0")
{
    Photos f;
    const std::string photos = "      - {image: red, camera: front}\n      - {image: green, camera: side}\n";
    // n = -gradient / |gradient|: facing the front camera (-y) by 60 %, the side one (-x) by 80 %.
    const glm::vec3 gradient(0.8f, 0.6f, 0.0f);
    auto weighted = f.load(photoNode(photos), gradient);
    const auto front = weighted->evaluateAs<PhotoCamera>("front"), side = weighted->evaluateAs<PhotoCamera>("side");
    const glm::dvec3 n = -glm::normalize(glm::dvec3(gradient));
    const double w0 = std::max(0.0, glm::dot(n, front->facing({}))), w1 = std::max(0.0, glm::dot(n, side->facing({})));
    const glm::vec4 blend = probeAt(*weighted, "look", {0, 0, 0});
    CHECK(blend.r == doctest::Approx(w0 / (w0 + w1)).epsilon(1e-3));
    CHECK(blend.g == doctest::Approx(w1 / (w0 + w1)).epsilon(1e-3));
    CHECK(blend.r + blend.g == doctest::Approx(1.0f).epsilon(1e-3));
    auto best = f.load(photoNode(photos, "    blend: best\n"), gradient);
    const glm::vec4 pick = probeAt(*best, "look", {0, 0, 0});
    CHECK(pick.g == doctest::Approx(1.0f));  // the side camera: 0.8 > 0.6
    CHECK(pick.r == doctest::Approx(0.0f));
    // The normal turned away from the side camera (+x outward): only the front one counts.
    auto away = f.load(photoNode(photos), {-0.8f, 0.6f, 0.0f});
    const glm::vec4 front_only = probeAt(*away, "look", {0, 0, 0});
    CHECK(front_only.r == doctest::Approx(1.0f));
    CHECK(front_only.g == doctest::Approx(0.0f));
    // Both cameras behind the surface: the base.
    auto behind = f.load(photoNode(photos), {-0.8f, -0.6f, 0.0f});
    CHECK(probeAt(*behind, "look", {0, 0, 0}).b == doctest::Approx(0.4f));
}

TEST_CASE("nodes/shader.photo: a key-photo stack is photo k exactly at time k, an even blend midway, and follows the scene's time")
{
    Photos f;
    const std::string stack = "  keys: {type: texture.stack, photos: [red, blue]}\n";
    for (double time : {0.0, 0.5, 1.0}) {
        auto s = f.load(stack + photoNode("      - {stack: keys, time: " + std::to_string(time) + ", camera: front}\n"), {0, 1, 0});
        const glm::vec4 out = probeAt(*s, "look", {0, 0, 0});
        CAPTURE(time);
        CHECK(out.r == doctest::Approx(1.0 - time).epsilon(1e-3));
        CHECK(out.b == doctest::Approx(time).epsilon(1e-3));
    }
    auto animated = f.load(stack + photoNode("      - {stack: keys, time: scene, camera: front}\n"), {0, 1, 0});
    ProbeCase c;
    c.time = 0.25f;
    const glm::vec4 out = runFragmentValue(animated->evaluateAs<FragmentValue>("look.color"), "color", c);
    CHECK(out.r == doctest::Approx(0.75f).epsilon(1e-3));
    CHECK(out.b == doctest::Approx(0.25f).epsilon(1e-3));
}

TEST_CASE("nodes/shader.photo: an empty label, an empty threshold, a stack without time and a camera that is not one are errors at their lines")
{
    Photos f;
    const std::string head = "  look:\n    type: shader.photo\n    base: base.out_value\n    gradient: grad.out_value\n";
    const int first = 15;  // the line of 'look:' in Photos::scene
    SceneError e = f.error(head + "    labels: tissue\n    label: 7\n    photos:\n      - {image: red, camera: front}\n", {0, 1, 0});
    CHECK(e.nodeId() == "look");
    CHECK(e.line() == first + 5);
    CHECK(e.message().find("a photo mapped to an empty label") != std::string::npos);
    e = f.error(head + "    threshold: {volume: ct, range: [5000, 6000]}\n    photos:\n      - {image: red, camera: front}\n", {0, 1, 0});
    CHECK(e.line() == first + 4);
    CHECK(e.message().find("empty region") != std::string::npos);
    e = f.error("  keys: {type: texture.stack, photos: [red]}\n" + head + "    labels: tissue\n    label: 1\n    photos:\n      - {stack: keys, camera: front}\n", {0, 1, 0});
    CHECK(e.line() == first + 1 + 7);
    CHECK(e.message().find("time") != std::string::npos);
    e = f.error(head + "    labels: tissue\n    label: 1\n    photos:\n      - {image: red, camera: red}\n", {0, 1, 0});
    CHECK(e.line() == first + 7);
    CHECK(e.message().find("camera") != std::string::npos);
}
