#include <doctest/doctest.h>

#include "runtime/render/image_compare.h"
#include "tests/support/harness.h"

using namespace mgr;
using namespace mgr::test;
namespace fs = std::filesystem;

namespace {
const std::string kPelvis = std::string(MGR_SOURCE_DIR) + "/scenes/phantom_pelvis.yaml";
const std::string kPlanning = std::string(MGR_SOURCE_DIR) + "/scenes/pelvis_planning.yaml";
}

TEST_CASE("cli/render: PNG and EXR, at the asked size, atomically")
{
    TempDir dir;
    const CommandResult png = runMgr("render " + kPelvis + " -o " + (dir / "p.png").string() + " --size 64x48 --no-cache");
    CHECK(png.code == 0);
    const Frame f = readFrame(dir / "p.png");
    CHECK(f.size == glm::ivec2(64, 48));
    CHECK(runMgr("render " + kPelvis + " -o " + (dir / "p.exr").string() + " --size 64x48 --no-cache").code == 0);
    const ImageDifference d = compareFrames(readFrame(dir / "p.exr"), f);
    CHECK(d.meanError < 0.005);  // the same picture, in float
    for (const auto& e : fs::directory_iterator(dir.path())) CHECK(e.path().filename().string().rfind(".tmp", 0) != 0);
}

TEST_CASE("cli/render: --frames renders a numbered orbit")
{
    TempDir dir;
    const CommandResult r = runMgr("render " + kPelvis + " -o " + (dir / "o.png").string() + " --size 32x32 --frames 0:4:2 --no-cache");
    CHECK(r.code == 0);
    CHECK(fs::exists(dir / "o_0000.png"));
    CHECK(fs::exists(dir / "o_0002.png"));
    CHECK_FALSE(fs::exists(dir / "o_0001.png"));
    // Half an orbit apart: front and back differ.
    CHECK(compareFrames(readFrame(dir / "o_0000.png"), readFrame(dir / "o_0002.png")).meanError > 0.005);
}

TEST_CASE("cli/render: --time T renders at that time, --time A:B:STEP a numbered sweep with the camera fixed")
{
    TempDir dir;
    const auto render = [&](const std::string& args) { return runMgr("render " + kPlanning + " --size 48x24 --no-cache " + args); };
    CHECK(render("-o " + (dir / "t0.png").string() + " --time 0").code == 0);
    CHECK(render("-o " + (dir / "t1.png").string() + " --time 1").code == 0);
    CHECK(render("-o " + (dir / "s.png").string() + " --time 0:1:0.5").code == 0);
    for (const char* name : {"s_0000.png", "s_0001.png", "s_0002.png"}) CHECK(fs::exists(dir / name));
    CHECK_FALSE(fs::exists(dir / "s_0003.png"));
    // The sweep's ends are the single frames at those times, and the bladder fills between them.
    CHECK(compareFrames(readFrame(dir / "s_0000.png"), readFrame(dir / "t0.png")).meanError < 1e-4);
    CHECK(compareFrames(readFrame(dir / "s_0002.png"), readFrame(dir / "t1.png")).meanError < 1e-4);
    CHECK(compareFrames(readFrame(dir / "t0.png"), readFrame(dir / "t1.png")).meanError > 0.002);
    for (const char* bad : {"--time 2", "--time 1:0:0.5", "--time 0:1:0", "--time x", "--time 0:1:0.5 --frames 0:4"}) {
        CAPTURE(bad);
        const CommandResult r = render("-o " + (dir / "bad.png").string() + " " + bad);
        CHECK(r.code == 2);
        CHECK(r.err.find("--time") != std::string::npos);
        CHECK_FALSE(fs::exists(dir / "bad.png"));
    }
}

TEST_CASE("cli/render: a time sweep as a video through ffmpeg")
{
    if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) {
        MESSAGE("skipped: no ffmpeg (tools/install-deps.sh installs it)");
        return;
    }
    TempDir dir;
    for (const char* name : {"sweep.mp4", "sweep.gif"}) {
        CAPTURE(name);
        const CommandResult r = runMgr("render " + kPlanning + " --size 51x25 --no-cache --time 0:1:0.25 --fps 10 -o " + (dir / name).string());
        CHECK(r.code == 0);
        CHECK(r.out.find("5 frames") != std::string::npos);
        REQUIRE(fs::exists(dir / name));
        CHECK(fs::file_size(dir / name) > 500);
    }
    // ffprobe reads back five frames, padded to an even size for H.264.
    const CommandResult probe = runCommand("ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames,width,height -of csv=p=0 " +
                                           (dir / "sweep.mp4").string());
    CHECK(probe.out.find("52,26,5") != std::string::npos);
    for (const auto& e : fs::directory_iterator(dir.path())) CHECK(e.path().filename().string().rfind(".tmp", 0) != 0);
}

TEST_CASE("cli/render: bad options and bad scenes exit 2 and write nothing")
{
    TempDir dir;
    const std::string out = (dir / "x.png").string();
    CommandResult r = runMgr("render " + kPelvis + " -o " + out + " --size 0x5");
    CHECK(r.code == 2);
    CHECK(r.err.find("--size") != std::string::npos);
    r = runMgr("render " + kPelvis + " -o " + (dir / "x.jpg").string());
    CHECK(r.code == 2);
    r = runMgr("render " + kPelvis + " -o " + out + " --set view.step=-1");
    CHECK(r.code == 2);
    CHECK(r.err.find("node 'view': step: -1 must be greater than 0") != std::string::npos);
    r = runMgr("render " + kPelvis + " -o " + out + " --view pelvis");
    CHECK(r.code == 2);
    CHECK(r.err.find("is not a compositor") != std::string::npos);
    CHECK(fs::is_empty(dir.path()));
}

TEST_CASE("cli/glsl and cli/bench")
{
    const CommandResult glsl = runMgr("glsl " + kPelvis);
    CHECK(glsl.code == 0);
    CHECK(glsl.out.find("#version 450 core") != std::string::npos);
    CHECK(glsl.out.find("mgr_tf1d(v_ct_value") != std::string::npos);
    const CommandResult bench = runMgr("bench " + kPelvis + " --frames 2 --size 32x32 --json --no-cache");
    CHECK(bench.code == 0);
    const Json j = Json::parse(bench.out);
    CHECK(j["frames"] == 2);
    CHECK(j["fps"].get<double>() > 0);
}

TEST_CASE("cli/render: --camera NAME and --path NAME, frames along the path and their time")
{
    TempDir dir;
    const std::string cameras = " --set 'output.cameras.side={azimuth: 90, elevation: 10}'"
                                " --set 'output.paths.sweep={frames: 3, keys: [{camera: {azimuth: 0}, time: 0}, {camera: side, time: 1}]}'";
    const auto render = [&](const std::string& args) { return runMgr("render " + kPlanning + " --size 48x24 --no-cache" + cameras + " " + args); };
    REQUIRE(render("-o " + (dir / "p.png").string() + " --path sweep").code == 0);
    for (const char* name : {"p_0000.png", "p_0001.png", "p_0002.png"}) CHECK(fs::exists(dir / name));
    CHECK_FALSE(fs::exists(dir / "p_0003.png"));
    CHECK(render("-o " + (dir / "front0.png").string() + " --set 'output.camera={azimuth: 0}' --time 0").code == 0);
    CHECK(render("-o " + (dir / "side1.png").string() + " --camera side --time 1").code == 0);
    CHECK(render("-o " + (dir / "side0.png").string() + " --camera side --time 0").code == 0);
    // The path's ends are its keys' cameras at their times; the named camera is another view.
    CHECK(compareFrames(readFrame(dir / "p_0000.png"), readFrame(dir / "front0.png")).meanError < 1e-4);
    CHECK(compareFrames(readFrame(dir / "p_0002.png"), readFrame(dir / "side1.png")).meanError < 1e-4);
    CHECK(compareFrames(readFrame(dir / "side0.png"), readFrame(dir / "front0.png")).meanError > 0.005);
    CHECK(compareFrames(readFrame(dir / "side1.png"), readFrame(dir / "side0.png")).meanError > 0.001);
    // --frames picks frames of the path.
    REQUIRE(render("-o " + (dir / "q.png").string() + " --path sweep --frames 1:3").code == 0);
    CHECK_FALSE(fs::exists(dir / "q_0000.png"));
    CHECK(compareFrames(readFrame(dir / "q_0001.png"), readFrame(dir / "p_0001.png")).meanError < 1e-4);
    const std::string out = (dir / "bad" / "x.png").string();
    fs::create_directory(dir / "bad");
    const std::pair<const char*, const char*> bad[] = {
        {"--path tour", "no camera path 'tour' in output.paths; it has sweep"},
        {"--camera back", "no camera 'back' in output.cameras; it has "},  // the scene's own, and side
        {"--path sweep --time 0.5", "--path or --time"},
        {"--path sweep --frames 0:9", "frames 0 to 2"},
        {"--path sweep --camera side", "not both"},
    };
    for (const auto& b : bad) {  // clang 14: no structured binding in CAPTURE
        CAPTURE(b.first);
        const CommandResult r = render("-o " + out + " " + b.first);
        CHECK(r.code == 2);
        CHECK(r.err.find(b.second) != std::string::npos);
    }
    CHECK(fs::is_empty(dir / "bad"));
}

TEST_CASE("cli/render: OpenImageIO is loaded only by a command that reads or writes a picture")
{
    // Its 260 libraries cost 0.2 s of each start (runtime/io/oiio/codec.h): validate and info
    // do without them, render loads them with MGR's image module.
    TempDir dir;
    const auto libraries = [](const std::string& args) { return runCommand("LD_DEBUG=libs " + std::string(MGR_BINARY) + " " + args).err; };
    const std::string validate = libraries("validate " + kPelvis);
    CHECK(validate.find("libyaml-cpp") != std::string::npos);  // LD_DEBUG works here
    CHECK(validate.find("libOpenImageIO") == std::string::npos);
    CHECK(libraries("info " + kPelvis + " --no-cache").find("libOpenImageIO") == std::string::npos);
    const std::string render = libraries("render " + kPelvis + " -o " + (dir / "p.png").string() + " --size 16x16 --no-cache");
    CHECK(render.find("libmgr_oiio.so") != std::string::npos);
    CHECK(render.find("libOpenImageIO") != std::string::npos);
    CHECK(fs::exists(dir / "p.png"));
}
