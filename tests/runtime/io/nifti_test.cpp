// NIfTI orientation as FSL and nibabel read it: the sform when sform_code > 0, else the qform
// when qform_code > 0, else the Analyze default. The files are made here: written by ITK, then
// their header edited byte by byte.
#include <doctest/doctest.h>

#include <limits>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>

#include "runtime/base/paths.h"
#include "runtime/io/nifti_header.h"
#include "runtime/io/volume_io.h"
#include "tests/support/harness.h"

using namespace mgr;
using namespace mgr::test;
namespace fs = std::filesystem;

namespace {

template <class T> void poke(std::string& bytes, std::size_t offset, T value) { std::memcpy(&bytes[offset], &value, sizeof value); }

// A 5 x 4 x 3 volume written by ITK as .nii, with the header's codes and transforms replaced.
struct NiftiFile {
    TempDir dir;
    fs::path file = dir / "v.nii";
    std::string bytes;

    NiftiFile()
    {
        Geometry g;
        g.size = {5, 4, 3};
        g.spacing = {2, 3, 4};
        writeVolumeFile(file, g, ScalarType::I16, [](int i, int j, int k) { return i + 10 * j + 100 * k; });
        bytes = readFile(file);
    }
    void codes(short qform, short sform)
    {
        poke(bytes, 252, qform);
        poke(bytes, 254, sform);
    }
    // srow_x, srow_y, srow_z: RAS mm of index (i, j, k)
    void sformRows(const float rows[3][4])
    {
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 4; ++c) poke(bytes, 280 + static_cast<std::size_t>(16 * r + 4 * c), rows[r][c]);
    }
    // A qform turned 90 degrees about z (quaternion b, c, d = 0, 0, sin 45), offset (10, 20, 30).
    void qformTurned()
    {
        poke(bytes, 256, 0.0f);
        poke(bytes, 260, 0.0f);
        poke(bytes, 264, static_cast<float>(std::sqrt(0.5)));
        poke(bytes, 268, 10.0f);
        poke(bytes, 272, 20.0f);
        poke(bytes, 276, 30.0f);
        poke(bytes, 76, 1.0f);  // qfac
    }
    Volume read()
    {
        writeText(file, bytes);
        return readVolume(file);
    }
};

// World (LPS) of a voxel index.
glm::dvec3 world(const Volume& v, glm::dvec3 index) { return v.geometry.indexToWorld(index); }

}  // namespace

TEST_CASE("runtime/io/nifti: a set sform wins over a qform that disagrees, as FSL and nibabel have it")
{
    NiftiFile f;
    f.qformTurned();
    const float rows[3][4] = {{-2, 0, 0, 90}, {0, 3, 0, -126}, {0, 0, 4, -72}};  // HarvardOxford's kind: x flipped
    f.sformRows(rows);
    f.codes(1, 4);
    const Volume v = f.read();
    // RAS (90, -126, -72) at index 0 is LPS (-90, 126, -72).
    const glm::dvec3 o = world(v, {0, 0, 0});
    CHECK(o.x == doctest::Approx(-90));
    CHECK(o.y == doctest::Approx(126));
    CHECK(o.z == doctest::Approx(-72));
    // i runs toward RAS -x = LPS +x, 2 mm a voxel; j toward RAS +y = LPS -y, 3 mm.
    const glm::dvec3 di = world(v, {1, 0, 0}) - o, dj = world(v, {0, 1, 0}) - o;
    CHECK(di.x == doctest::Approx(2));
    CHECK(dj.y == doctest::Approx(-3));
    CHECK(readVolumeInfo(f.file).orientation.find("sform (MNI), preferred to the qform") == 0);
    const CommandResult info = runMgr("info " + f.file.string());
    CHECK(info.out.find("placed by:  sform (MNI)") != std::string::npos);
}

TEST_CASE("runtime/io/nifti: without an sform the qform places the grid")
{
    NiftiFile f;
    f.qformTurned();
    const float rows[3][4] = {{1, 0, 0, 500}, {0, 1, 0, 500}, {0, 0, 1, 500}};  // ignored: sform_code 0
    f.sformRows(rows);
    f.codes(1, 0);
    const Volume v = f.read();
    const glm::dvec3 o = world(v, {0, 0, 0});
    CHECK(o.x == doctest::Approx(-10));  // RAS (10, 20, 30)
    CHECK(o.y == doctest::Approx(-20));
    CHECK(o.z == doctest::Approx(30));
    // Turned 90 degrees about z: i (2 mm) runs along RAS +y, which is LPS -y.
    const glm::dvec3 di = world(v, {1, 0, 0}) - o;
    CHECK(di.x == doctest::Approx(0).epsilon(1e-5));
    CHECK(di.y == doctest::Approx(-2));
    CHECK(readVolumeInfo(f.file).orientation == "qform (scanner)");
}

TEST_CASE("runtime/io/nifti: with neither, the Analyze default: x flipped, the grid centred")
{
    NiftiFile f;
    f.codes(0, 0);
    const Volume v = f.read();
    const glm::dvec3 centre = world(v, {2, 1.5, 1});  // the middle of 5 x 4 x 3
    CHECK(centre.x == doctest::Approx(0).epsilon(1e-9));
    CHECK(centre.y == doctest::Approx(0).epsilon(1e-9));
    CHECK(centre.z == doctest::Approx(0).epsilon(1e-9));
    // Radiological: index i runs toward the patient's right, RAS -x, which is LPS +x.
    CHECK((world(v, {1, 0, 0}) - world(v, {0, 0, 0})).x == doctest::Approx(2));
    CHECK(readVolumeInfo(f.file).orientation.find("neither") == 0);
}

TEST_CASE("runtime/io/nifti: a big-endian header is read in its own byte order, a singular sform is refused")
{
    NiftiFile f;
    std::string header = f.bytes.substr(0, 348);
    const float rows[3][4] = {{-2, 0, 0, 90}, {0, 3, 0, -126}, {0, 0, 4, -72}};
    f.sformRows(rows);
    f.codes(0, 2);
    const auto little = niftiOrientation(reinterpret_cast<const unsigned char*>(f.bytes.data()), 348);
    REQUIRE(little);
    // Swap every field the orientation reads: sizeof_hdr, dim, pixdim, codes, srow.
    std::string big = f.bytes.substr(0, 348);
    auto swap = [&](std::size_t at, std::size_t n) { std::reverse(big.begin() + static_cast<long>(at), big.begin() + static_cast<long>(at + n)); };
    swap(0, 4);
    for (std::size_t k = 0; k < 8; ++k) swap(40 + 2 * k, 2);
    for (std::size_t k = 0; k < 8; ++k) swap(76 + 4 * k, 4);
    swap(252, 2);
    swap(254, 2);
    for (std::size_t k = 0; k < 12; ++k) swap(280 + 4 * k, 4);
    const auto swapped = niftiOrientation(reinterpret_cast<const unsigned char*>(big.data()), 348);
    REQUIRE(swapped);
    CHECK(swapped->geometry.origin.x == doctest::Approx(little->geometry.origin.x));
    CHECK(swapped->geometry.spacing.y == doctest::Approx(3));
    const float flat[3][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 0, 0}};  // k maps nowhere
    f.sformRows(flat);
    CHECK_THROWS_AS(f.read(), IoError);
}

TEST_CASE("runtime/io/nifti: a vox_offset past any file, NaN or infinite is an error, not a cast out of range (found by fuzzing)")
{
    for (const float offset : {4.5e27f, std::numeric_limits<float>::infinity(), 1e12f}) {
        CAPTURE(offset);
        NiftiFile f;
        poke(f.bytes, 108, offset);
        CHECK_THROWS_WITH_AS(f.read(), doctest::Contains("truncated"), IoError);
    }
    NiftiFile f;  // NaN: MGR leaves it to ITK, which reads the voxels after the header
    poke(f.bytes, 108, std::numeric_limits<float>::quiet_NaN());
    CHECK(f.read().voxelCount() == 60u);
}

TEST_CASE("runtime/io/nifti: non-finite transforms and bad dimensions are refused before ITK, which would abort (found by fuzzing)")
{
    struct Case {
        std::size_t offset;
        float value;
        short qform, sform;
        const char* says;
    };
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    for (const Case c : {Case{80, nan, 1, 0, "pixdim[1]"}, Case{264, inf, 1, 0, "quatern/qoffset[2]"},
                         Case{300, nan, 0, 2, "srow[5]"}, Case{112, inf, 0, 0, "scl_slope/scl_inter[0]"}}) {
        CAPTURE(c.says);
        NiftiFile f;
        f.codes(c.qform, c.sform);
        poke(f.bytes, c.offset, c.value);
        const std::string expected = std::string("a broken NIfTI header: ") + c.says + " is not a finite number";
        CHECK_THROWS_WITH_AS(f.read(), doctest::Contains(expected.c_str()), IoError);
    }
    NiftiFile f;
    poke(f.bytes, 40, short(9));
    CHECK_THROWS_WITH_AS(f.read(), doctest::Contains("dim[0] is 9"), IoError);
    NiftiFile g;
    poke(g.bytes, 44, short(0));
    CHECK_THROWS_WITH_AS(g.read(), doctest::Contains("dim[2] is 0"), IoError);
    // Finite but absurd: an sform entry near FLT_MAX (ITK's orientation code never returns on
    // it: tests/fuzz/corpus/volume_header/nifti_huge_srow.nii), a voxel a kilometre wide.
    for (const Case c : {Case{288, -1.7e38f, 0, 1, "srow[2] is -1.7e+38"}, Case{84, 5e6f, 1, 0, "pixdim[2] is 5e+06"}}) {
        CAPTURE(c.says);
        NiftiFile h;
        h.codes(c.qform, c.sform);
        poke(h.bytes, c.offset, c.value);
        CHECK_THROWS_WITH_AS(h.read(), doctest::Contains(c.says), IoError);
    }
    CHECK_THROWS_AS(readVolume(fs::path(MGR_SOURCE_DIR) / "tests" / "fuzz" / "corpus" / "volume_header" / "nifti_huge_srow.nii"), IoError);
    // ITK reads a header whose sizeof_hdr is wrong when its magic is "n+1", so the checks
    // hold for it too (CI's fuzz run: nifti_bad_sizeof_hdr.nii hung ITK the same way).
    NiftiFile wrongSize;
    wrongSize.codes(0, 1);
    poke(wrongSize.bytes, 0, 0x6036015c);
    poke(wrongSize.bytes, 288, -1.7e38f);
    CHECK_THROWS_WITH_AS(wrongSize.read(), doctest::Contains("srow[2] is -1.7e+38"), IoError);
    CHECK_THROWS_AS(readVolume(fs::path(MGR_SOURCE_DIR) / "tests" / "fuzz" / "corpus" / "volume_header" / "nifti_bad_sizeof_hdr.nii"), IoError);
    // Nor does the magic have to say version 1: nifti1_io takes "n+2" (up to "n+9") in a
    // 348-byte header as NIfTI, and an sform entry near FLT_MAX there hung ITK's SVD of it
    // (CI's fuzz run: nifti_magic_n2.nii).
    for (const char* magic : {"n+2", "ni9"}) {
        CAPTURE(magic);
        NiftiFile otherMagic;
        otherMagic.codes(1, 1);
        poke(otherMagic.bytes, 0, 0x6036015c);
        std::memcpy(otherMagic.bytes.data() + 344, magic, 4);
        poke(otherMagic.bytes, 288, -1.7e38f);
        CHECK_THROWS_WITH_AS(otherMagic.read(), doctest::Contains("srow[2] is -1.7e+38"), IoError);
    }
    CHECK_THROWS_AS(readVolume(fs::path(MGR_SOURCE_DIR) / "tests" / "fuzz" / "corpus" / "volume_header" / "nifti_magic_n2.nii"), IoError);
    NiftiFile sformUnused;  // a garbage sform with sform_code 0 is not read, so not refused
    sformUnused.codes(1, 0);
    poke(sformUnused.bytes, 300, nan);
    CHECK(sformUnused.read().voxelCount() == 60u);
}
