#include <doctest/doctest.h>

#include <cmath>

#include <glm/glm.hpp>

#include "runtime/glsl/program_builder.h"
#include "runtime/model/plane.h"
#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;

TEST_CASE("fragments/plane_line: samples within width mm of the plane take the line colour, the rest keep theirs")
{
    auto plane = std::make_shared<Plane>();
    plane->point = {10, 0, 0};
    plane->normal = glm::normalize(glm::dvec3(1, 1, 0));
    const Json params = {{"width", 0.6}, {"line", {1.0, 0.9, 0.2, 1.0}}};
    auto run = [&](double d) {
        ProbeCase p;
        p.inputs["color"] = glm::vec4(0.1f, 0.2f, 0.3f, 0.4f);
        p.inputs["plane"] = std::static_pointer_cast<const PortValue>(plane);
        p.position = glm::vec3(plane->point + d * plane->normal + glm::dvec3(0, 0, 7));  // anywhere along the plane
        return runFragment("plane_line", params, p);
    };
    for (double d : {0.0, 0.3, -0.55, 0.58}) {
        CAPTURE(d);
        const glm::vec4 c = run(d);
        CHECK(c.r == doctest::Approx(1.0f));
        CHECK(c.b == doctest::Approx(0.2f));
        CHECK(c.a == doctest::Approx(1.0f));
    }
    for (double d : {0.65, -0.7, 5.0, -40.0}) {
        CAPTURE(d);
        const glm::vec4 c = run(d);
        CHECK(c.r == doctest::Approx(0.1f));
        CHECK(c.a == doctest::Approx(0.4f));
    }
}

TEST_CASE("fragments/plane_line: on an axial slice a sagittal plane is one vertical line that moves with the plane")
{
    const std::string dir = (shaderDir() / "fragments").string();
    auto scene = [&](double x) {
        return "mgr: 1\nnodes:\n  pelvis: {type: image.phantom, kind: pelvis}\n"
               "  ct: {type: shader.fragment, file: " + dir + "/sample.glsl, inputs: {volume: pelvis.intensity}}\n"
               "  win: {type: shader.fragment, file: " + dir + "/window.glsl, inputs: {value: ct.value}, params: {center: 40, width: 400}}\n"
               "  grey: {type: shader.fragment, file: " + dir + "/grayscale.glsl, inputs: {level: win.windowed}, params: {opacity: 1, ramp: false}}\n"
               "  sag: {type: shape.plane, orientation: sagittal, position: " + std::to_string(x) + "}\n"
               "  line: {type: shader.fragment, file: " + dir + "/plane_line.glsl, inputs: {color: grey.color, plane: sag},"
               " params: {width: 2.5, line: [1, 0, 1, 1]}}\n"
               "  view: {type: compositor.slice_view, volume: pelvis.intensity, orientation: axial, location: -40, color: line.lined}\n";
    };
    FrameRequest r;
    r.size = {160, 120};  // about 2.4 mm a pixel: the line, 5 mm wide, is two pixels
    // The line's pixels (magenta: no grey has green far below red and blue): their columns.
    auto columns = [&](double x) {
        auto f = loadYaml(scene(x));
        const Frame frame = renderView(*f, "view", r);
        std::vector<double> cols;
        int rows = 0, lastRow = -1;
        for (int y = 0; y < frame.size.y; ++y)
            for (int c = 0; c < frame.size.x; ++c) {
                const float* p = &frame.rgba[4 * (static_cast<size_t>(y) * frame.size.x + c)];
                if (p[0] > 0.8f && p[2] > 0.8f && p[1] < 0.3f) {
                    cols.push_back(c);
                    if (y != lastRow) ++rows, lastRow = y;
                }
            }
        REQUIRE(rows > frame.size.y / 2);  // it crosses the slice from top to bottom
        double mean = 0, spread = 0;
        for (double c : cols) mean += c / static_cast<double>(cols.size());
        for (double c : cols) spread = std::max(spread, std::abs(c - mean));
        CHECK(spread <= 2.0);  // one vertical line, a pixel or two wide
        return mean;
    };
    const double a = columns(-30), b = columns(0), c = columns(30);
    CAPTURE(a);
    CAPTURE(b);
    CAPTURE(c);
    CHECK(b - a > 5.0);                                  // it moves with the plane, patient left to the right
    CHECK((c - b) == doctest::Approx(b - a).epsilon(0.1));  // by equal steps for equal mm
}
