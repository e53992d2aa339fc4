#include <doctest/doctest.h>

#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {

Frame sagittal(const std::vector<std::string>& overrides, double time = 0.0)
{
    auto f = loadFile(std::filesystem::path(MGR_SOURCE_DIR) / "scenes" / "pelvis_planning.yaml", overrides);
    FrameRequest r;
    r.size = {160, 160};
    r.background = {0, 0, 0, 1};
    r.time = time;
    return f->evaluateAs<FrameSource>("sagittal")->render(r);
}

// Isodose line pixels are coloured; the CT under them is grey.
bool coloured(const Frame& f, std::size_t p)
{
    const float* c = &f.rgba[4 * p];
    return std::abs(c[0] - c[1]) > 0.02f || std::abs(c[1] - c[2]) > 0.02f;
}

}  // namespace

TEST_CASE("scenes/pelvis_planning: a rigid error moves the anatomy while the isodose lines stay where the plan put them")
{
    const Frame planned = sagittal({});
    const Frame moved = sagittal({"pelvis.transform.translate=[0,0,8]"});
    const Frame turned = sagittal({"pelvis.transform.rotate=[6,0,0]"});
    std::size_t lines = 0, changed = 0, turnedChanged = 0, linesMoved = 0;
    for (std::size_t p = 0; p < planned.rgba.size() / 4; ++p) {
        lines += coloured(planned, p);
        linesMoved += coloured(planned, p) != coloured(moved, p);
        if (coloured(planned, p) || coloured(moved, p)) continue;
        changed += std::abs(planned.rgba[4 * p] - moved.rgba[4 * p]) > 0.05f;
        turnedChanged += !coloured(turned, p) && std::abs(planned.rgba[4 * p] - turned.rgba[4 * p]) > 0.05f;
    }
    CHECK(lines > 200);
    CHECK(linesMoved == 0);
    CHECK(changed > 500);       // the CT moved under the lines
    CHECK(turnedChanged > 500);
}
