#include <doctest/doctest.h>

#include <fstream>

#include "runtime/render/image_compare.h"
#include "runtime/render/output.h"
#include "tests/support/gl_harness.h"

using namespace mgr;
using namespace mgr::test;
namespace fs = std::filesystem;

namespace {
// Per scene: the least SSIM and the most mean error accepted against the golden image. Mesa
// versions differ a little in filtering and transcendental functions; the numbers allow that,
// not a changed picture.
struct Tolerance {
    double ssim = 0.97;
    double meanError = 0.015;
};
// A golden image: the file, and the time and view it shows.
struct Golden {
    fs::path file;
    double time = 0;
    std::string view;
};

const std::map<std::string, Tolerance> kTolerances{{"ct_head", {0.96, 0.02}}, {"ct_head_photo", {0.96, 0.02}}};

bool needsData(const fs::path& scene)
{
    std::ifstream in(scene);
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    return text.find("../data/") != std::string::npos;
}
}  // namespace

TEST_CASE("golden: every scene renders as its golden image, and none is blank")
{
    int compared = 0;
    for (const auto& entry : fs::directory_iterator(fs::path(MGR_SOURCE_DIR) / "scenes")) {
        if (entry.path().extension() != ".yaml") continue;
        const std::string name = entry.path().stem().string();
        CAPTURE(name);
        if (needsData(entry.path()) && !haveSampleData()) {
            MESSAGE("skipped " << name << ": run tools/fetch-data.sh");
            continue;
        }
        auto scene = loadFile(entry.path());
        const fs::path golden = fs::path(MGR_TEST_DIR) / "golden" / (name + ".png");
        REQUIRE_MESSAGE(fs::exists(golden), "no golden image: look at the render, then run tools/update-golden.sh");
        // NAME.png: the output view at the scene's time; NAME-tT.png, where there is one, at
        // time T; NAME-vVIEW.png, the view VIEW.
        std::vector<Golden> goldens{{golden, outputRequest(scene->scene).time, outputView(scene->scene)}};
        for (const auto& other : fs::directory_iterator(golden.parent_path())) {
            const std::string stem = other.path().stem().string();
            if (other.path().extension() != ".png" || stem.rfind(name + "-", 0) != 0 || stem.size() < name.size() + 3) continue;
            const char kind = stem[name.size() + 1];
            const std::string rest = stem.substr(name.size() + 2);
            if (kind == 't') goldens.push_back({other.path(), std::stod(rest), outputView(scene->scene)});
            if (kind == 'v') goldens.push_back({other.path(), outputRequest(scene->scene).time, rest});
        }
        for (const Golden& g : goldens) {
            const std::string file = g.file.filename().string();
            CAPTURE(file);
            FrameRequest request = outputRequest(scene->scene);
            request.size = {128, 128};
            request.time = g.time;
            const Frame frame = renderView(*scene, g.view, request);
            const ImageStats stats = imageStats(frame);
            CHECK_MESSAGE(stats.spread > 0.02, "the picture is (nearly) constant");
            CHECK_MESSAGE(stats.covered > 0.05, "the picture is (nearly) all background");
            const Tolerance t = kTolerances.count(name) ? kTolerances.at(name) : Tolerance{};
            const ImageDifference d = compareFrames(frame, readFrame(g.file));
            CAPTURE(d.ssim);
            CAPTURE(d.meanError);
            CHECK(d.ssim >= t.ssim);
            CHECK(d.meanError <= t.meanError);
            ++compared;
        }
    }
    CHECK(compared >= (haveSampleData() ? 2 : 1));
}

TEST_CASE("golden: a blank image fails the comparison against a real one")
{
    const fs::path golden = fs::path(MGR_TEST_DIR) / "golden" / "phantom_pelvis.png";
    REQUIRE(fs::exists(golden));
    const Frame real = readFrame(golden);
    Frame blank = real;
    std::fill(blank.rgba.begin(), blank.rgba.end(), 0.0f);
    for (size_t i = 3; i < blank.rgba.size(); i += 4) blank.rgba[i] = 1.0f;
    CHECK(compareFrames(real, blank).ssim < 0.9);
    CHECK(imageStats(blank).spread < 0.02);
    CHECK(compareFrames(real, real).ssim == doctest::Approx(1.0));
}

TEST_CASE("golden: the output block's defaults are the scene schema's")
{
    SchemaRegistry schemas;
    const std::string& key = schemas.load(fs::path(MGR_SOURCE_DIR) / "schemas" / "scene.schema.json");
    const FrameRequest r;
    CHECK((*schemas.defaultAt(key, {"output", "size"}))[0] == r.size.x);
    CHECK((*schemas.defaultAt(key, {"output", "camera", "fov"})) == r.camera.fov);
    CHECK((*schemas.defaultAt(key, {"output", "camera", "azimuth"})) == r.camera.azimuth);
    CHECK((*schemas.defaultAt(key, {"output", "background"}))[3] == r.background.a);
}
