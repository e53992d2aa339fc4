#include <doctest/doctest.h>

#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {

// A 6^3 field, 2 mm voxels from the origin, with H(x) = (1.5, -2, x index) mm.
std::shared_ptr<Field> rampField()
{
    Geometry g;
    g.size = {6, 6, 6};
    g.spacing = {2, 2, 2};
    auto f = std::make_shared<Field>();
    static_cast<Volume&>(*f) = Volume::allocate(g, ScalarType::F32, 3);
    for (int k = 0; k < 6; ++k)
        for (int j = 0; j < 6; ++j)
            for (int i = 0; i < 6; ++i) {
                const size_t n = f->index(i, j, k);
                f->set(n, 0, 1.5);
                f->set(n, 1, -2.0);
                f->set(n, 2, i);
            }
    return f;
}

}  // namespace

TEST_CASE("fragments/warp_pull: the sample moves by amount * time * H, trilinear, 0 outside the grid")
{
    ProbeCase c;
    c.inputs["field"] = PortValuePtr(rampField());
    c.position = {5.0f, 4.0f, 6.0f};  // x index 2.5: H = (1.5, -2, 2.5)
    c.time = 0.5f;
    glm::vec4 r = runFragment("warp_pull", {}, c);
    CHECK(r.x == doctest::Approx(5.0 + 0.75));
    CHECK(r.y == doctest::Approx(4.0 - 1.0));
    CHECK(r.z == doctest::Approx(6.0 + 1.25));
    r = runFragment("warp_pull", {{"amount", -2.0}}, c);
    CHECK(r.x == doctest::Approx(5.0 - 1.5));
    CHECK(r.z == doctest::Approx(6.0 - 2.5));
    c.time = 0.0f;  // t = 0: the undeformed position
    r = runFragment("warp_pull", {}, c);
    CHECK(glm::vec3(r) == glm::vec3(5.0f, 4.0f, 6.0f));
    c.time = 1.0f;
    c.position = {40.0f, 4.0f, 6.0f};  // outside the grid: unmoved
    r = runFragment("warp_pull", {}, c);
    CHECK(glm::vec3(r) == glm::vec3(40.0f, 4.0f, 6.0f));
}

// ---------------------------------------------------------------------------------------------
// In the compositors: the analytic pelvis in an axial slice view, plain and pulled along a field.

#include <filesystem>
#include <functional>

#include "runtime/glsl/program_builder.h"
#include "runtime/io/volume_io.h"

namespace {

namespace fs = std::filesystem;

std::string fragmentFile(const std::string& name) { return (shaderDir() / "fragments" / (name + ".glsl")).string(); }

// A field on `g`, H(world) per voxel centre, written as a vector NRRD.
void writeField(const fs::path& file, const Geometry& g, const std::function<glm::dvec3(const glm::dvec3&)>& h)
{
    Volume v = Volume::allocate(g, ScalarType::F32, 3);
    for (int k = 0; k < g.size.z; ++k)
        for (int j = 0; j < g.size.y; ++j)
            for (int i = 0; i < g.size.x; ++i) {
                const glm::dvec3 d = h(g.indexToWorld({i, j, k}));
                for (int c = 0; c < 3; ++c) v.set(v.index(i, j, k), c, d[c]);
            }
    writeVolume(v, file);
}

Geometry pelvisGeometry()
{
    auto f = loadYaml("mgr: 1\nnodes:\n  pelvis: {type: image.phantom, kind: pelvis}\n");
    return f->evaluateAs<Volume>("pelvis.intensity")->geometry;
}

// `plain` and `warped` axial views at z = -40 through the pelvis in a soft-tissue window;
// `warped` pulls along the fields (chained in order). `dose` views tint the prostate's dose,
// sampled where the anatomy is or where the unwarped point is.
std::string warpScene(const std::vector<fs::path>& fields, const std::string& precision = "float32")
{
    std::string s = "mgr: 1\nnodes:\n"
                    "  pelvis: {type: image.phantom, kind: pelvis}\n"
                    "  v: {type: shader.fragment, file: " + fragmentFile("sample") + ", inputs: {volume: pelvis.intensity}}\n"
                    "  w: {type: shader.fragment, file: " + fragmentFile("window") + ", inputs: {value: v.value}, params: {center: 40, width: 400}}\n"
                    "  g: {type: shader.fragment, file: " + fragmentFile("grayscale") + ", inputs: {level: w.windowed}, params: {opacity: 1.0, ramp: false}}\n"
                    "  plain: {type: compositor.slice_view, volume: pelvis.intensity, orientation: axial, location: -40, color: g.color}\n";
    std::string previous;
    for (size_t k = 0; k < fields.size(); ++k) {
        const std::string n = std::to_string(k);
        s += "  field" + n + ": {type: image.field, file: " + fields[k].string() + ", precision: " + precision + "}\n";
        s += "  pull" + n + ": {type: shader.fragment, file: " + fragmentFile("warp_pull") + ", inputs: {field: field" + n +
             (previous.empty() ? "" : ", position: " + previous + ".warped") + "}}\n";
        previous = "pull" + n;
    }
    s += "  warped: {type: compositor.slice_view, volume: pelvis.intensity, orientation: axial, location: -40, color: g.color, position: " +
         previous + ".warped}\n";
    s += "  here: {type: shader.fragment, file: " + fragmentFile("unwarped") + "}\n"
         "  dose_fixed: {type: shader.fragment, file: " + fragmentFile("sample") + ", inputs: {volume: pelvis.dose, position: here.position}}\n"
         "  tint: {type: shader.fragment, file: " + fragmentFile("dose_overlay") + ", inputs: {color: g.color, dose: dose_fixed.value}, "
         "params: {threshold: 10, maximum: 60, opacity: 1.0}}\n"
         "  dose_view: {type: compositor.slice_view, volume: pelvis.intensity, orientation: axial, location: -40, color: tint.tinted, position: " +
         previous + ".warped}\n"
         "  dose_moving: {type: shader.fragment, file: " + fragmentFile("sample") + ", inputs: {volume: pelvis.dose}}\n"
         "  tint_moving: {type: shader.fragment, file: " + fragmentFile("dose_overlay") + ", inputs: {color: g.color, dose: dose_moving.value}, "
         "params: {threshold: 10, maximum: 60, opacity: 1.0}}\n"
         "  dose_moving_view: {type: compositor.slice_view, volume: pelvis.intensity, orientation: axial, location: -40, color: tint_moving.tinted, "
         "position: " + previous + ".warped}\n";
    return s;
}

Frame renderAt(SceneFixture& f, const std::string& view, double time)
{
    FrameRequest r;
    r.size = {96, 80};
    r.background = {0, 0, 0, 1};
    r.time = time;
    return f.evaluateAs<FrameSource>(view)->render(r);
}

double largestDifference(const Frame& a, const Frame& b)
{
    double most = 0;
    for (size_t i = 0; i < a.rgba.size(); ++i) most = std::max(most, std::abs(double(a.rgba[i]) - b.rgba[i]));
    return most;
}

double windowed(double hu) { return std::clamp((hu - (40.0 - 200.0)) / 400.0, 0.0, 1.0); }

// Every pixel whose pulled point has voxel centres around it shows the CPU's trilinear value there.
int compareWithCpu(SceneFixture& f, double time, const std::function<glm::dvec3(const glm::dvec3&)>& pulledFrom)
{
    const auto ct = f.evaluateAs<Volume>("pelvis.intensity");
    const auto view = f.evaluateAs<FrameSource>("warped");
    const Frame frame = renderAt(f, "warped", time);
    int compared = 0;
    for (int y = 2; y < frame.size.y; y += 5)
        for (int x = 1; x < frame.size.x; x += 5) {
            const glm::dvec3 world = *view->worldAt({x + 0.5, y + 0.5}, frame.size);
            const glm::dvec3 source = pulledFrom(world);
            // The field (on the CT's grid) covers the pixel, and the CT's voxel centres the pulled point.
            if (!ct->containsIndex(ct->geometry.worldToIndex(world)) || !ct->containsIndex(ct->geometry.worldToIndex(source))) continue;
            CAPTURE(x);
            CAPTURE(y);
            CHECK(frame.rgba[4 * static_cast<size_t>(y * frame.size.x + x)] == doctest::Approx(windowed(ct->sampleLinear(source))).epsilon(0.01));
            ++compared;
        }
    return compared;
}

}  // namespace

TEST_CASE("fragments/warp_pull: t = 0 is the undeformed render, and a zero field changes nothing at any t")
{
    TempDir dir;
    const Geometry g = pelvisGeometry();
    writeField(dir / "wavy.nrrd", g, [](const glm::dvec3& p) { return glm::dvec3(6.0 * std::sin(p.y / 20.0), 4.0, -3.0); });
    writeField(dir / "zero.nrrd", g, [](const glm::dvec3&) { return glm::dvec3(0.0); });
    auto wavy = loadYaml(warpScene({dir / "wavy.nrrd"}));
    const Frame plain = renderAt(*wavy, "plain", 0.0);
    CHECK(imageStats(plain).spread > 0.05);
    CHECK(largestDifference(renderAt(*wavy, "warped", 0.0), plain) == 0.0);
    CHECK(largestDifference(renderAt(*wavy, "warped", 1.0), plain) > 0.1);  // and it does move
    auto zero = loadYaml(warpScene({dir / "zero.nrrd"}));
    for (double t : {0.25, 0.5, 1.0}) CHECK(largestDifference(renderAt(*zero, "warped", t), plain) == 0.0);
}

TEST_CASE("fragments/warp_pull: a constant field shifts content by -t d, a smooth one matches the CPU's resampling")
{
    TempDir dir;
    const Geometry g = pelvisGeometry();
    const glm::dvec3 d{12.0, -6.0, 0.0};
    writeField(dir / "constant.nrrd", g, [&](const glm::dvec3&) { return d; });
    auto constant = loadYaml(warpScene({dir / "constant.nrrd"}));
    for (double t : {0.5, 1.0}) {
        CAPTURE(t);
        CHECK(compareWithCpu(*constant, t, [&](const glm::dvec3& x) { return x + t * d; }) > 100);
    }
    // A smooth field at t = 1: the GPU pull against the CPU's I0(X + H(X)), both trilinear.
    auto wave = [](const glm::dvec3& p) { return glm::dvec3(8.0 * std::sin(p.y / 25.0), 5.0 * std::cos(p.x / 30.0), 0.0); };
    writeField(dir / "smooth.nrrd", g, wave);
    auto smooth = loadYaml(warpScene({dir / "smooth.nrrd"}));
    const auto field = smooth->evaluateAs<Field>("field0");
    const auto h = [&](const glm::dvec3& x) { return glm::dvec3(field->sampleLinear(x, 0), field->sampleLinear(x, 1), field->sampleLinear(x, 2)); };
    CHECK(compareWithCpu(*smooth, 1.0, [&](const glm::dvec3& x) { return x + h(x); }) > 100);

    // The seed's 8-bit field: the GPU decodes its bytes to the values the CPU rounded them to,
    // and those stay within 1/32 voxel of the float field's.
    auto bytes = loadYaml(warpScene({dir / "smooth.nrrd"}, "uint8"));
    const auto quantized = bytes->evaluateAs<Field>("field0");
    REQUIRE(quantized->storage == Field::Storage::Byte);
    const auto hq = [&](const glm::dvec3& x) {
        return glm::dvec3(quantized->sampleLinear(x, 0), quantized->sampleLinear(x, 1), quantized->sampleLinear(x, 2));
    };
    // llvmpipe filters 8-bit texels at 8-bit precision (the seed's "interpolated at low
    // precision"): up to 1/16 voxel more, which shows only on steep edges.
    const auto ct = bytes->evaluateAs<Volume>("pelvis.intensity");
    const auto view = bytes->evaluateAs<FrameSource>("warped");
    const Frame frame = renderAt(*bytes, "warped", 1.0);
    int compared = 0, close = 0;
    double most = 0;
    for (int y = 2; y < frame.size.y; y += 5)
        for (int x = 1; x < frame.size.x; x += 5) {
            const glm::dvec3 world = *view->worldAt({x + 0.5, y + 0.5}, frame.size);
            const glm::dvec3 source = world + hq(world);
            if (!ct->containsIndex(ct->geometry.worldToIndex(world)) || !ct->containsIndex(ct->geometry.worldToIndex(source))) continue;
            const double cpu = windowed(ct->sampleLinear(source)), gpu = frame.rgba[4 * static_cast<size_t>(y * frame.size.x + x)];
            ++compared;
            close += std::abs(gpu - cpu) <= 0.01 * std::max(cpu, 0.01);
            most = std::max(most, std::abs(gpu - cpu));
        }
    CHECK(compared > 100);
    CHECK(close >= 0.95 * compared);
    CHECK(most < 0.05);
    double worst = 0;
    for (double x = -150; x <= 150; x += 7.3)
        for (double y = -100; y <= 100; y += 9.1) worst = std::max(worst, glm::length(hq({x, y, -40}) - h({x, y, -40})));
    const double voxel = std::min({g.spacing.x, g.spacing.y, g.spacing.z});
    CHECK(worst <= std::sqrt(3.0) * voxel / 32 + 1e-6);
    CHECK(worst > 0.0);
}

TEST_CASE("fragments/warp_pull: chained fields step one after the other")
{
    TempDir dir;
    const Geometry g = pelvisGeometry();
    const glm::dvec3 d{10.0, 4.0, 0.0};
    writeField(dir / "whole.nrrd", g, [&](const glm::dvec3&) { return d; });
    writeField(dir / "half.nrrd", g, [&](const glm::dvec3&) { return d / 2.0; });
    writeField(dir / "zero.nrrd", g, [](const glm::dvec3&) { return glm::dvec3(0.0); });
    auto single = loadYaml(warpScene({dir / "whole.nrrd"}));
    const Frame once = renderAt(*single, "warped", 0.8);
    auto withZero = loadYaml(warpScene({dir / "whole.nrrd", dir / "zero.nrrd"}));
    CHECK(largestDifference(renderAt(*withZero, "warped", 0.8), once) == 0.0);
    auto halves = loadYaml(warpScene({dir / "half.nrrd", dir / "half.nrrd"}));  // X + t d/2 + t d/2
    CHECK(largestDifference(renderAt(*halves, "warped", 0.8), once) < 1e-4);
}

// Red minus green is the dose tint alone: mix(grey, tint, w) has r - g = 0.9 w whatever the grey.
std::vector<double> tintOf(const Frame& frame)
{
    std::vector<double> out(frame.rgba.size() / 4);
    for (size_t p = 0; p < out.size(); ++p) out[p] = frame.rgba[4 * p] - frame.rgba[4 * p + 1];
    return out;
}

TEST_CASE("fragments/warp_pull: a dose sampled at the unwarped point stays fixed in world while the anatomy moves")
{
    TempDir dir;
    writeField(dir / "shift.nrrd", pelvisGeometry(), [](const glm::dvec3&) { return glm::dvec3(15.0, 0.0, 0.0); });
    auto f = loadYaml(warpScene({dir / "shift.nrrd"}));
    const Frame before = renderAt(*f, "dose_view", 0.0), after = renderAt(*f, "dose_view", 1.0);
    CHECK(largestDifference(before, after) > 0.1);  // the anatomy moved
    const auto a = tintOf(before), b = tintOf(after);
    int tinted = 0;
    double most = 0;
    for (size_t p = 0; p < a.size(); ++p) {
        if (a[p] > 0.05) ++tinted;
        most = std::max(most, std::abs(a[p] - b[p]));
    }
    CHECK(tinted > 50);
    CHECK(most < 1e-4);
    // The control: a dose sampled where the anatomy is taken moves with it.
    const auto moving = tintOf(renderAt(*f, "dose_moving_view", 1.0));
    double moved = 0;
    for (size_t p = 0; p < a.size(); ++p) moved = std::max(moved, std::abs(a[p] - moving[p]));
    CHECK(moved > 0.3);
}

TEST_CASE("fragments/warp_pull: the ray caster keeps empty-space skipping under a warp, and the picture is the same")
{
    const std::string dir = (shaderDir() / "fragments").string();
    const std::string scene = "mgr: 1\nnodes:\n"
                              "  pelvis: {type: image.phantom, kind: pelvis, pelvis: {bladder_fill: 0.2, fill_to: 1.0}, displacement: {convention: pull}}\n"
                              "  filling: {type: image.field, volume: pelvis.displacement}\n"
                              "  pull: {type: shader.fragment, file: " + dir + "/warp_pull.glsl, inputs: {field: filling}}\n"
                              "  v: {type: shader.fragment, file: " + dir + "/sample.glsl, inputs: {volume: pelvis.intensity}}\n"
                              "  w: {type: shader.fragment, file: " + dir + "/window.glsl, inputs: {value: v.value}, params: {center: 40, width: 80}}\n"
                              "  g: {type: shader.fragment, file: " + dir + "/grayscale.glsl, inputs: {level: w.windowed}, params: {opacity: 0.3}}\n"
                              "  skipping: {type: compositor.raycast, volume: pelvis.intensity, color: g.color, position: pull.warped}\n"
                              "  every: {type: compositor.raycast, volume: pelvis.intensity, color: g.color, position: pull.warped, empty_space: 'off'}\n"
                              // Chained halves: the second step reads its field where the first has moved the sample.
                              "  half_a: {type: shader.fragment, file: " + dir + "/warp_pull.glsl, inputs: {field: filling}, params: {amount: 1.0}}\n"
                              "  half_b: {type: shader.fragment, file: " + dir + "/warp_pull.glsl, inputs: {field: filling, position: half_a.warped}, params: {amount: 1.0}}\n"
                              "  chain_skipping: {type: compositor.raycast, volume: pelvis.intensity, color: g.color, position: half_b.warped}\n"
                              "  chain_every: {type: compositor.raycast, volume: pelvis.intensity, color: g.color, position: half_b.warped, empty_space: 'off'}\n";
    auto f = loadYaml(scene);
    const auto skipping = f->evaluateAs<FrameSource>("skipping");
    CHECK(skipping->describe().find("empty-space skipping") != std::string::npos);
    CHECK(f->evaluateAs<FrameSource>("every")->describe().find("empty-space skipping") == std::string::npos);
    for (double t : {0.0, 0.5, 1.0}) {
        CAPTURE(t);
        const Frame a = renderAt(*f, "skipping", t), b = renderAt(*f, "every", t);
        CHECK(imageStats(a).spread > 0.05);
        MESSAGE("t " << t << ": largest difference " << largestDifference(a, b));
        CHECK(largestDifference(a, b) < 1e-6);  // without the grown grid: 0.02 at t = 1
        CHECK(largestDifference(renderAt(*f, "chain_skipping", t), renderAt(*f, "chain_every", t)) < 1e-6);
    }
    CHECK(f->evaluateAs<FrameSource>("chain_skipping")->describe().find("empty-space skipping") != std::string::npos);
}
