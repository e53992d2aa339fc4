#include <doctest/doctest.h>
#include <sys/stat.h>

#include "nodes/shape/m3d.h"
#include "runtime/base/limits.h"
#include "runtime/base/paths.h"
#include "runtime/io/image2d_io.h"
#include "runtime/io/label_table.h"
#include "runtime/io/mesh_io.h"
#include "runtime/io/volume_io.h"
#include "tests/support/harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {
// Every reader of a file the user names, by the extension it expects.
const std::vector<std::pair<std::string, std::function<void(const std::filesystem::path&)>>>& readers()
{
    static const std::vector<std::pair<std::string, std::function<void(const std::filesystem::path&)>>> all{
        {".yaml", [](const auto& p) { readFile(p); }},
        {".nrrd", [](const auto& p) { readVolume(p); }},
        {".nii", [](const auto& p) { readVolumeInfo(p); }},
        {".txt", [](const auto& p) { readLabelTable(p); }},
        {".lut", [](const auto& p) { readColorLut(p); }},
        {".byu", [](const auto& p) { readMesh(p); }},
        {".obj", [](const auto& p) { readMesh(p); }},
        {".glb", [](const auto& p) { readMesh(p); }},
        {".png", [](const auto& p) { readImage2D(p); }},
        {".m3d", [](const auto& p) { readM3d(p); }},
    };
    return all;
}

std::string errorOf(const std::function<void(const std::filesystem::path&)>& read, const std::filesystem::path& p)
{
    try {
        read(p);
    } catch (const IoError& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST_CASE("runtime/base/limits: a FIFO, a folder or a device is refused by every reader, without blocking")
{
    TempDir dir;
    for (const auto& reader : readers()) {
        const std::string& ext = reader.first;
        const auto& read = reader.second;
        CAPTURE(ext);
        const auto fifo = dir / ("pipe" + ext);
        REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);  // nobody writes to it: a read would block forever
        CHECK(errorOf(read, fifo).find("not a regular file") != std::string::npos);
        const auto folder = dir / ("folder" + ext);
        std::filesystem::create_directory(folder);
        if (ext != ".nrrd" && ext != ".nii")  // a volume may be a DICOM folder
            CHECK(errorOf(read, folder).find("is a folder") != std::string::npos);
    }
    for (const auto& reader : readers()) {
        const std::string& ext = reader.first;
        const auto& read = reader.second;
        CAPTURE(ext);
        const auto zero = dir / ("zero" + ext);
        std::filesystem::create_symlink("/dev/zero", zero);  // endless: a read would never end
        CHECK(errorOf(read, zero).find("not a regular file") != std::string::npos);
    }
}

TEST_CASE("runtime/base/limits: sizes parse with units, and the budget refuses before allocating")
{
    CHECK(parseByteSize("512M") == 512ull << 20);
    CHECK(parseByteSize("2G") == 2ull << 30);
    CHECK(parseByteSize("1.5GiB") == 3ull << 29);
    CHECK(parseByteSize("100000") == 100000u);
    CHECK(parseByteSize(" 64 kb ") == 64ull << 10);
    CHECK_FALSE(parseByteSize("lots"));
    CHECK_FALSE(parseByteSize("-1G"));
    CHECK_FALSE(parseByteSize("3X"));
    CHECK_FALSE(parseByteSize("1e30"));

    setMemoryBudget(1 << 20);
    CHECK_NOTHROW(checkBudget("v", "s", 1 << 20));
    CHECK_THROWS_WITH_AS(checkBudget("v.nrrd", "512 x 512 x 8 x 1 int16", 4 << 20),
                         doctest::Contains("v.nrrd: 512 x 512 x 8 x 1 int16 would need 4.0 MiB, more than the memory budget of 1.0 MiB"),
                         IoError);
    TempDir dir;
    Geometry g;
    g.size = {64, 64, 64};  // 512 KiB of int16: over a budget of 256 KiB
    writeVolumeFile(dir / "v.nrrd", g, ScalarType::I16, [](int i, int, int) { return i; });
    setMemoryBudget(256 << 10);
    CHECK_THROWS_WITH_AS(readVolume(dir / "v.nrrd"), doctest::Contains("64 x 64 x 64 x 1 int16 would need 512.0 KiB"), IoError);
    setMemoryBudget(0);
    CHECK(readVolume(dir / "v.nrrd").voxelCount() == 64u * 64u * 64u);
}

TEST_CASE("runtime/base/limits: mgr --max-memory refuses a volume over it, naming file and sizes, exit 2")
{
    TempDir dir;
    Geometry g;
    g.size = {64, 64, 64};
    writeVolumeFile(dir / "v.nrrd", g, ScalarType::I16, [](int i, int, int) { return i; });
    writeText(dir / "s.yaml", "mgr: 1\nnodes:\n  ct: {type: image.volume, file: v.nrrd}\n");
    const auto refused = runMgr("--max-memory 256K export " + (dir / "s.yaml").string() + " --node ct -o " + (dir / "out.nrrd").string());
    CHECK(refused.code == 2);
    CHECK(refused.err.find("s.yaml:3:") != std::string::npos);
    CHECK(refused.err.find("v.nrrd") != std::string::npos);
    CHECK(refused.err.find("would need 512.0 KiB, more than the memory budget of 256.0 KiB") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(dir / "out.nrrd"));
    CHECK(runMgr("--max-memory 1M export " + (dir / "s.yaml").string() + " --node ct -o " + (dir / "out.nrrd").string()).code == 0);
    CHECK(runMgr("--max-memory lots validate " + (dir / "s.yaml").string()).code == 2);
}
