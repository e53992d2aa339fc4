#include <doctest/doctest.h>

#include <cmath>

#include "runtime/render/frame.h"

#include "tests/support/harness.h"

using namespace mgr;
using namespace mgr::test;

TEST_CASE("cli: --version and --help on every command")
{
    const CommandResult version = runMgr("--version");
    CHECK(version.code == 0);
    CHECK(version.out.find("mgr " MGR_VERSION) != std::string::npos);
    for (const char* command : {"validate", "info", "probe", "export"}) {
        CAPTURE(command);
        const CommandResult help = runMgr(std::string(command) + " --help");
        CHECK(help.code == 0);
        CHECK(help.out.find("Usage") != std::string::npos);
        CHECK(help.out.find("--set") != std::string::npos);
    }
}

TEST_CASE("cli: a wrong command line exits 2")
{
    CHECK(runMgr("frobnicate").code == 2);
    CHECK(runMgr("probe").code == 2);
}

namespace {
struct CliScene {
    TempDir dir;
    std::string scene;
    CliScene()
    {
        Geometry g;
        g.size = {8, 8, 8};
        g.spacing = {2, 2, 2};
        g.origin = {-8, -8, -8};
        writeVolumeFile(dir / "ct.nrrd", g, ScalarType::I16, [](int i, int, int) { return i * 100 - 300; });
        scene = (dir / "s.yaml").string();
        writeText(scene, "mgr: 1\nnodes:\n  ct: {type: image.volume, file: ct.nrrd, units: HU}\n"
                         "  hi: {type: image.segment, source: ct, threshold: [100, 1000], name: dense}\n");
    }
};
}  // namespace

TEST_CASE("cli: validate, info, probe and export on a scene")
{
    CliScene s;
    const CommandResult valid = runMgr("validate " + s.scene);
    CHECK(valid.code == 0);
    CHECK(valid.out.find("ok (2 nodes)") != std::string::npos);

    const CommandResult info = runMgr("info " + s.scene + " --no-cache");
    CHECK(info.code == 0);
    CHECK(info.out.find("order:      ct -> hi") != std::string::npos);
    CHECK(info.out.find("8 x 8 x 8 int16") != std::string::npos);

    // x = 1 mm is between voxel i = 4 (100 HU) and i = 5 (200 HU).
    const CommandResult probe = runMgr("probe " + s.scene + " --node ct --at 1,0,0 --no-cache");
    CHECK(probe.code == 0);
    CHECK(probe.out.find("value: 150 HU (linear)") != std::string::npos);
    const CommandResult label = runMgr("probe " + s.scene + " --node hi --at 4,0,0 --no-cache");
    CHECK(label.out.find("label 1 dense") != std::string::npos);

    const std::string out = (s.dir / "hi.nii.gz").string();
    const CommandResult exported = runMgr("export " + s.scene + " --node hi -o " + out + " --no-cache");
    CHECK(exported.code == 0);
    CHECK(runMgr("info " + out + " --labels").out.find("256 voxels") != std::string::npos);  // x = 4..7
}

TEST_CASE("cli: --set overrides and is validated, errors exit 2 and write nothing")
{
    CliScene s;
    const CommandResult set = runMgr("probe " + s.scene + " --node hi --at -8,0,0 --set hi.threshold=[-1000,1000] --no-cache");
    CHECK(set.out.find("label 1") != std::string::npos);

    const std::string out = (s.dir / "never.nrrd").string();
    const CommandResult bad = runMgr("export " + s.scene + " --node hi -o " + out + " --set hi.threshold=[5] --no-cache");
    CHECK(bad.code == 2);
    CHECK(bad.err.find("error: node 'hi': threshold: expected at least 2 items, got 1") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(out));
}

TEST_CASE("cli: a mistyped command is named with the closest one, and data given as a scene says what it is")
{
    const CommandResult typo = runMgr("rendr x.yaml -o x.png");
    CHECK(typo.code == 2);
    CHECK(typo.err.find("'rendr' is not a command (did you mean 'render'?)") != std::string::npos);
    CHECK(runMgr("frobnicate").err.find("did you mean") == std::string::npos);  // nothing close: no guess
    CliScene s;
    const std::string volume = (s.dir / "ct.nrrd").string();
    for (const std::string command : {"render " + volume + " -o " + (s.dir / "x.png").string(), "validate " + volume, "bench " + volume}) {
        CAPTURE(command);
        const CommandResult r = runMgr(command);
        CHECK(r.code == 2);
        CHECK(r.err.find(volume + ": error: this is a volume, not a scene") != std::string::npos);
        CHECK(r.err.find("mgr view " + volume + "` opens it in a default scene") != std::string::npos);
    }
    CHECK_FALSE(std::filesystem::exists(s.dir / "x.png"));
    writeText(s.dir / "m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    CHECK(runMgr("render " + (s.dir / "m.obj").string() + " -o y.png").err.find("this is a mesh, not a scene") != std::string::npos);
}

TEST_CASE("cli: a missing file is worded alike everywhere, a --set typo in the output block blames the command line, and a missing output folder is named before any work")
{
    CliScene s;
    const std::string missing = (s.dir / "none.yaml").string();
    for (const std::string command : {"validate " + missing, "info " + missing, "render " + missing + " -o x.png", "info " + (s.dir / "none.nrrd").string()}) {
        CAPTURE(command);
        const CommandResult r = runMgr(command);
        CHECK(r.code == 2);
        CHECK(r.err.find("': no such file or folder") != std::string::npos);
    }
    const CommandResult typo = runMgr("info " + s.scene + " --set output.camera.azimut=90 --no-cache");
    CHECK(typo.code == 2);
    CHECK(typo.err.find("command line (--set output.camera.azimut=90): error: output.camera.azimut: unknown key 'azimut' (did you mean 'azimuth'?)") !=
          std::string::npos);
    const std::string nowhere = (s.dir / "no" / "such" / "hi.nrrd").string();
    const CommandResult exported = runMgr("export " + s.scene + " --node hi -o " + nowhere + " --no-cache");
    CHECK(exported.code == 2);
    CHECK(exported.err.find("command line: error: -o: '" + nowhere + "': the folder '" + (s.dir / "no" / "such").string() + "' does not exist") !=
          std::string::npos);
    CHECK(exported.err.find("ITK") == std::string::npos);
}

TEST_CASE("cli: probe outside the grid exits 2 and says where the grid is")
{
    CliScene s;
    const CommandResult r = runMgr("probe " + s.scene + " --node ct --at 100,0,0 --no-cache");
    CHECK(r.code == 2);
    CHECK(r.out.find("value:  outside the grid") != std::string::npos);
    CHECK(r.err.find("--at: 100, 0, 0 mm (LPS) lies outside the grid of 'ct': x -8 .. 6, y -8 .. 6, z -8 .. 6 mm") != std::string::npos);
    CHECK(runMgr("probe " + s.scene + " --node ct --at 6,6,6 --no-cache").code == 0);  // the last voxel's centre is inside
}

TEST_CASE("cli: probe takes Slicer's RAS points with --ras and says LPS")
{
    CliScene s;
    // RAS (-1, 0, 0) is LPS (1, 0, 0): between 100 and 200 HU.
    const CommandResult r = runMgr("probe " + s.scene + " --node ct --at -1,0,0 --ras --no-cache");
    CHECK(r.code == 0);
    CHECK(r.out.find("world:  1, 0, 0 mm (LPS) = -1, 0, 0 mm (RAS)") != std::string::npos);
    CHECK(r.out.find("value: 150 HU (linear)") != std::string::npos);
    CHECK(runMgr("info " + (s.dir / "ct.nrrd").string()).out.find("origin:     -8, -8, -8 mm (LPS)") != std::string::npos);
}

TEST_CASE("cli: compare --min-ssim exits 1 below the threshold, 0 at or above it")
{
    TempDir dir;
    Frame a, b;
    a.size = b.size = {32, 32};
    for (int i = 0; i < 32 * 32; ++i)
        for (int c = 0; c < 4; ++c) {
            a.rgba.push_back(c == 3 ? 1.0f : 0.5f + 0.4f * std::sin(i * 0.37f));
            b.rgba.push_back(c == 3 ? 1.0f : 0.5f + 0.4f * std::sin(i * 0.37f + 1.0f));
        }
    writeFrame(a, dir / "a.png");
    writeFrame(b, dir / "b.png");
    const std::string files = (dir / "a.png").string() + " " + (dir / "b.png").string();
    const CommandResult low = runMgr("compare " + files + " --min-ssim 0.9");
    CHECK(low.code == 1);
    CHECK(low.err.find("is below --min-ssim 0.9000") != std::string::npos);
    CHECK(runMgr("compare " + files).code == 0);
    CHECK(runMgr("compare " + (dir / "a.png").string() + " " + (dir / "a.png").string() + " --min-ssim 0.999").code == 0);
    CHECK(runMgr("compare " + files + " --min-ssim 2").code == 2);  // not an SSIM
}

TEST_CASE("cli: bash completion is made from the command definitions, and completes commands and each command's options")
{
    const CommandResult script = runMgr("completion bash");
    REQUIRE(script.code == 0);
    TempDir dir;
    writeText(dir / "completion.bash", script.out);
    auto complete = [&](const std::string& words, int at) {
        return runCommand("bash -c 'source " + (dir / "completion.bash").string() + "; COMP_WORDS=(" + words + "); COMP_CWORD=" +
                          std::to_string(at) + "; _mgr; echo \"${COMPREPLY[*]}\"'").out;
    };
    CHECK(complete("mgr ren", 1) == "render\n");
    CHECK(complete("mgr compare --mi", 2) == "--min-ssim\n");
    CHECK(complete("mgr probe --r", 2) == "--ras\n");
    CHECK(complete("mgr s", 1).find("schema") != std::string::npos);
    CHECK(runMgr("completion zsh").code == 2);
}

TEST_CASE("cli: info on the sample data")
{
    if (!haveSampleData()) {
        MESSAGE("skipped: run tools/fetch-data.sh");
        return;
    }
    const CommandResult ct = runMgr(std::string("info ") + MGR_DATA_DIR + "/cranium/ct.nrrd");
    CHECK(ct.code == 0);
    CHECK(ct.out.find("dimensions: 256 x 256 x 108") != std::string::npos);
    CHECK(ct.out.find("spacing:    0.957031 x 0.957031 x 1.5 mm") != std::string::npos);
    CHECK(ct.out.find("HU") != std::string::npos);
    const CommandResult table = runMgr(std::string("info ") + MGR_DATA_DIR + "/mricron/aal.nii.txt");
    CHECK(table.out.find("labels:     116") != std::string::npos);
}

TEST_CASE("cli: info on a mesh file: counts, bounds in LPS, closed or open, area and volume, and the reader's errors")
{
    const std::string vtk = std::string(MGR_TEST_DIR) + "/runtime/io/vtk/";
    const CommandResult sphere = runMgr("info " + vtk + "sphere-51-binary.vtk");
    CHECK(sphere.code == 0);
    CHECK(sphere.out.find("mesh:       34 vertices, 64 triangles") != std::string::npos);
    CHECK(sphere.out.find("bounds:     [5.24472, 14.7553] x [-24.7553, -15.2447] x [25, 35] mm (LPS)") != std::string::npos);
    CHECK(sphere.out.find("closed, encloses 426.") != std::string::npos);  // a coarse r = 5 sphere: under 4/3 pi 125 = 523.6
    // Slicer's RAS tag: the same sphere, x and y negated.
    CHECK(runMgr("info " + vtk + "sphere-ras.vtk").out.find("[-14.7553, -5.24472] x [15.2447, 24.7553]") != std::string::npos);
    const CommandResult open = runMgr(std::string("info ") + MGR_TEST_DIR + "/scenes/bad/fixtures/open_triangle.obj");
    CHECK(open.out.find("50 mm2, open") != std::string::npos);
    const CommandResult grid = runMgr(std::string("info ") + MGR_TEST_DIR + "/scenes/bad/fixtures/tetra_grid.vtk");
    CHECK(grid.code == 2);
    CHECK(grid.out.empty());
    CHECK(grid.err.find("tetra_grid.vtk':4: is a VTK UNSTRUCTURED_GRID dataset") != std::string::npos);
}
