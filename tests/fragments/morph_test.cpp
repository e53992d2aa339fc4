#include <doctest/doctest.h>

#include <functional>

#include "runtime/glsl/program_builder.h"
#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {

// 32 x 4 x 4 voxels of 1 mm from x = 0.5 with value(x) at the voxel centres.
std::shared_ptr<Volume> image(const std::function<double(double)>& value)
{
    Geometry g;
    g.size = {32, 4, 4};
    g.origin = {0.5, 0.5, 0.5};
    auto v = std::make_shared<Volume>(Volume::allocate(g, ScalarType::F32));
    for (int k = 0; k < 4; ++k)
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 32; ++i) v->set(v->index(i, j, k), 0, value(i + 0.5));
    v->computeRange();
    return v;
}

std::shared_ptr<Field> constantField(const glm::dvec3& d)
{
    Geometry g;
    g.size = {32, 4, 4};
    g.origin = {0.5, 0.5, 0.5};
    auto f = std::make_shared<Field>();
    static_cast<Volume&>(*f) = Volume::allocate(g, ScalarType::F32, 3);
    for (size_t i = 0; i < f->voxelCount(); ++i)
        for (int c = 0; c < 3; ++c) f->set(i, c, d[c]);
    return f;
}

float morph(const PortValuePtr& from, const PortValuePtr& to, const PortValuePtr& field, float x, float time)
{
    ProbeCase c;
    c.inputs["from"] = from;
    c.inputs["to"] = to;
    c.inputs["field"] = field;
    c.position = {x, 2.0f, 2.0f};
    c.time = time;
    return runFragment("morph", {}, c).x;
}

}  // namespace

TEST_CASE("fragments/morph: I0 at t = 0 and I1 at t = 1 exactly, whatever the field")
{
    const auto i0 = image([](double x) { return 3.0 * x; });
    const auto i1 = image([](double) { return 7.0; });
    const auto h = constantField({2.5, 0, 0});
    for (float x : {8.0f, 12.3f, 20.0f}) {
        CAPTURE(x);
        CHECK(morph(i0, i1, h, x, 0.0f) == doctest::Approx(3.0 * x));
        CHECK(morph(i0, i1, h, x, 1.0f) == 7.0f);
    }
}

TEST_CASE("fragments/morph: where the field explains the change, each frame is I0 moved t along it")
{
    // I1(x) = I0(x + 4): a pure shift, H = (4, 0, 0).
    const auto i0 = image([](double x) { return x * x / 10.0; });
    const auto i1 = image([](double x) { return (x + 4.0) * (x + 4.0) / 10.0; });
    const auto h = constantField({4, 0, 0});
    for (float t : {0.25f, 0.5f, 0.75f}) {
        CAPTURE(t);
        const double x = 12.0, moved = x + t * 4.0;
        // Both terms sample the same point of the same parabola (trilinear: exact on a quadratic
        // up to the interpolation's chord error, at most 1/40 here).
        CHECK(morph(i0, i1, h, 12.0f, t) == doctest::Approx(moved * moved / 10.0).epsilon(0.01));
    }
}

TEST_CASE("fragments/morph: images on different grids are an error at the second one's line")
{
    const std::string dir = (shaderDir() / "fragments").string();
    const SceneError e = expectSceneError("mgr: 1\nnodes:\n"
                                          "  pelvis: {type: image.phantom, kind: pelvis, displacement: {convention: pull}}\n"
                                          "  h: {type: image.field, volume: pelvis.displacement}\n"
                                          "  m:\n"
                                          "    type: shader.fragment\n"
                                          "    file: " + dir + "/morph.glsl\n"
                                          "    inputs:\n"
                                          "      from: pelvis.intensity\n"
                                          "      to: pelvis.dose\n"
                                          "      field: h\n");
    CHECK(e.nodeId() == "m");
    CHECK(e.line() == 10);  // "to:"
    CHECK(e.message().find("'pelvis.dose' is not on the grid of 'pelvis.intensity' (38 x 35 x 35 at 4 x 4 x 4 mm") != std::string::npos);
    CHECK(e.message().find("morph needs them on one grid") != std::string::npos);
}
