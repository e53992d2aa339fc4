#include <doctest/doctest.h>

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>

#include <cstring>
#include <fstream>

#include "runtime/base/paths.h"
#include "runtime/io/dicom_series.h"
#include "runtime/io/volume_io.h"
#include "runtime/engine/scene_error.h"
#include "tests/support/dicom_series.h"
#include "tests/support/harness.h"

using namespace mgr;
using namespace mgr::test;
namespace fs = std::filesystem;

namespace {
Geometry obliqueGrid()
{
    Geometry g;
    g.size = {7, 6, 5};
    g.spacing = {0.8, 0.9, 2.5};
    g.origin = {-12.5, 30.25, 100};
    const double c = std::cos(0.3), s = std::sin(0.3);
    g.direction = glm::dmat3(c, s, 0, -s, c, 0, 0, 0, 1);  // rotated 0.3 rad about z
    return g;
}

double ramp(int i, int j, int k) { return i - 3 * j + 40 * k - 100; }

void checkSameGeometry(const Geometry& a, const Geometry& b)
{
    CHECK(a.size == b.size);
    for (int c = 0; c < 3; ++c) {
        CHECK(a.spacing[c] == doctest::Approx(b.spacing[c]).epsilon(1e-5));
        CHECK(a.origin[c] == doctest::Approx(b.origin[c]).epsilon(1e-5));
        for (int r = 0; r < 3; ++r) CHECK(a.direction[c][r] == doctest::Approx(b.direction[c][r]).epsilon(1e-5));
    }
}
}  // namespace

TEST_CASE("runtime/io: NRRD, NIfTI and MetaImage keep type, geometry, values and window")
{
    TempDir dir;
    Volume v = makeVolume(obliqueGrid(), ScalarType::I16, ramp);
    v.window = Window{40, 400};
    for (const char* name : {"v.nrrd", "v.nii.gz", "v.nii", "v.mha"}) {
        CAPTURE(name);
        writeVolume(v, dir / name);
        const Volume r = readVolume(dir / name);
        CHECK(r.scalar == ScalarType::I16);
        checkSameGeometry(r.geometry, v.geometry);
        CHECK(r.data == v.data);
        CHECK(r.range[0].min == doctest::Approx(ramp(0, 5, 0)));
        CHECK(r.range[0].max == doctest::Approx(ramp(6, 0, 4)));
    }
    const Volume nrrd = readVolume(dir / "v.nrrd");
    REQUIRE(nrrd.window.has_value());
    CHECK(nrrd.window->width == doctest::Approx(400));
}

TEST_CASE("runtime/io: a failed write leaves no file")
{
    TempDir dir;
    const Volume v = makeVolume(obliqueGrid(), ScalarType::I16, ramp);
    CHECK_THROWS_AS(writeVolume(v, dir / "v.unknownformat"), IoError);
    CHECK_THROWS_AS(writeVolume(v, dir / "missing" / "v.nrrd"), IoError);
    CHECK(fs::is_empty(dir.path()));
}

TEST_CASE("runtime/io: multi-component float volumes keep their components")
{
    TempDir dir;
    Geometry g;
    g.size = {3, 2, 2};
    Volume v = Volume::allocate(g, ScalarType::F32, 3);
    for (std::size_t i = 0; i < v.voxelCount(); ++i)
        for (int c = 0; c < 3; ++c) v.set(i, c, static_cast<double>(i) + 0.25 * c);
    writeVolume(v, dir / "field.nrrd");
    const Volume r = readVolume(dir / "field.nrrd");
    CHECK(r.components == 3);
    CHECK(r.at(5, 2) == doctest::Approx(5.5));
}

TEST_CASE("runtime/io: truncated NRRD and NIfTI files name expected and actual bytes")
{
    TempDir dir;
    // Detached raw data: the header names the data file; 7 x 6 x 5 int16 needs 420 bytes.
    writeText(dir / "v.nhdr", "NRRD0004\ntype: short\ndimension: 3\nsizes: 7 6 5\nencoding: raw\n"
                              "endian: little\ndata file: v.raw\n");
    writeText(dir / "v.raw", std::string(100, '\0'));
    CHECK_THROWS_WITH_AS(readVolumeInfo(dir / "v.nhdr"),
                         doctest::Contains("v.raw': truncated: expected 420 bytes (0 of header + 7 x 6 x 5 x 1 int16), "
                                           "the file has 100"),
                         IoError);
    // An uncompressed NIfTI cut short: vox_offset (352) + 420 expected.
    writeVolume(makeVolume(obliqueGrid(), ScalarType::I16, ramp), dir / "v.nii");
    fs::resize_file(dir / "v.nii", 500);
    CHECK_THROWS_WITH_AS(readVolumeInfo(dir / "v.nii"), doctest::Contains("expected 772 bytes"), IoError);
    // An Analyze header in a .nii (no magic, vox_offset 0) holds its voxels itself: ITK read a
    // cut one as if whole (found by fuzzing: tests/fuzz/corpus/volume_header/analyze_nii_cut).
    std::string analyze = readFile(dir / "v.nii").substr(0, 400);  // short of 420 even from byte 0
    std::memset(analyze.data() + 344, 0, 4);    // no magic
    std::memset(analyze.data() + 108, 0, 4);    // vox_offset 0
    std::memset(analyze.data() + 252, 0, 4);    // no qform or sform
    writeText(dir / "a.nii", analyze);
    CHECK_THROWS_WITH_AS(readVolumeInfo(dir / "a.nii"), doctest::Contains("expected 420 bytes (0 of header"), IoError);
    fs::copy_file(fs::path(MGR_SOURCE_DIR) / "tests" / "fuzz" / "corpus" / "volume_header" / "analyze_nii_cut", dir / "found.nii");
    CHECK_THROWS_WITH_AS(readVolume(dir / "found.nii"), doctest::Contains("truncated"), IoError);
}

TEST_CASE("runtime/io: compressed MetaImage data needs a CompressedDataSize its file holds")
{
    TempDir dir;
    const std::string head = "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\n";
    // MetaIO takes a missing size from the stream's length, and a failed stream's as 2^63.
    writeText(dir / "none.mha", head + "CompressedData = true\nElementDataFile = LOCAL\nxxxxxxxx");
    CHECK_THROWS_WITH_AS(readVolume(dir / "none.mha"), doctest::Contains("without a CompressedDataSize"), IoError);
    writeText(dir / "big.mha", head + "CompressedData = T\nCompressedDataSize = 4000\nElementDataFile = LOCAL\nxxxxxxxx");
    CHECK_THROWS_WITH_AS(readVolume(dir / "big.mha"), doctest::Contains("CompressedDataSize 4000 is more than"), IoError);
    // A header key with a NUL byte is no text header (the fuzzer's finding, which asked MetaIO
    // for 2^63 bytes: tests/fuzz/corpus/volume_header/metaio_nul_compressed).
    static constexpr char kNulKey[] = "Element\0DataFile = LOCAL\n";
    writeText(dir / "nul.mha", head + std::string(kNulKey, sizeof kNulKey - 1));
    CHECK_THROWS_WITH_AS(readVolume(dir / "nul.mha"), doctest::Contains(":5: a NUL byte"), IoError);
    fs::copy_file(fs::path(MGR_SOURCE_DIR) / "tests" / "fuzz" / "corpus" / "volume_header" / "metaio_nul_compressed", dir / "found.mha");
    CHECK_THROWS_AS(readVolume(dir / "found.mha"), IoError);
    // A string value longer than MetaIO's 255-byte fields (the fuzzer's finding, which made its
    // strcpy abort: tests/fuzz/corpus/volume_header/metaio_long_value).
    writeText(dir / "long.mha", "ObjectType = Im" + std::string(300, '0') + "age\nNDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\nElementDataFile = LOCAL\nxxxxxxxx");
    CHECK_THROWS_WITH_AS(readVolume(dir / "long.mha"), doctest::Contains(":1: a MetaImage header value of 305 characters for ObjectType"), IoError);
    fs::copy_file(fs::path(MGR_SOURCE_DIR) / "tests" / "fuzz" / "corpus" / "volume_header" / "metaio_long_value", dir / "found_long.mha");
    CHECK_THROWS_AS(readVolume(dir / "found_long.mha"), IoError);
    // A line without '=': MetaIO reads a key on across it, and an ElementDataFile pattern hidden
    // that way reached its printf (tests/fuzz/corpus/volume_header/metaio_key_across_lines).
    writeText(dir / "joined.mha", "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\nKKKK\nElementType = MET_UCHAR\nElementDataFile = LOCAL\nxxxxxxxx");
    CHECK_THROWS_WITH_AS(readVolume(dir / "joined.mha"), doctest::Contains(":4: a MetaImage header line without '='"), IoError);
    fs::copy_file(fs::path(MGR_SOURCE_DIR) / "tests" / "fuzz" / "corpus" / "volume_header" / "metaio_key_across_lines", dir / "found_joined.mha");
    CHECK_THROWS_AS(readVolume(dir / "found_joined.mha"), IoError);
    // A compressed volume MGR wrote itself still reads: the check refuses nothing real.
    writeVolume(makeVolume(obliqueGrid(), ScalarType::I16, ramp), dir / "ok.mha");
    CHECK(readVolume(dir / "ok.mha").voxelCount() == 210u);
}

TEST_CASE("runtime/io: a cut .nii.gz is reported, not read as zeros")
{
    TempDir dir;
    Geometry g;
    g.size = {64, 64, 32};
    // Noise-like values so that gzip cannot squeeze the file to nothing.
    writeVolumeFile(dir / "v.nii.gz", g, ScalarType::I16, [](int i, int j, int k) { return (i * 7919 + j * 104729 + k * 1299709) % 2000; });
    std::ifstream in(dir / "v.nii.gz", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    writeText(dir / "cut.nii.gz", bytes.substr(0, bytes.size() / 2));
    CHECK_NOTHROW(readVolumeInfo(dir / "v.nii.gz"));
    CHECK_THROWS_WITH_AS(readVolume(dir / "cut.nii.gz"), doctest::Contains("expected 262496 bytes once decompressed"),
                         IoError);
}

TEST_CASE("runtime/io: raw files as the seed read them")
{
    TempDir dir;
    RawLayout layout;
    layout.size = {4, 3, 2};
    layout.scalar = ScalarType::U16;
    layout.spacing = {1, 1, 3};
    std::string bytes(4 * 3 * 2 * 2, '\0');
    for (int i = 0; i < 24; ++i) {
        const std::uint16_t v = static_cast<std::uint16_t>(1000 + i);
        std::memcpy(&bytes[static_cast<std::size_t>(2 * i)], &v, 2);
    }
    SUBCASE("no header")
    {
        writeText(dir / "a.raw", bytes);
        const Volume v = readRawVolume(dir / "a.raw", layout);
        CHECK(v.at(v.index(1, 2, 1)) == 1000 + 1 + 4 * 2 + 12);
        CHECK(v.geometry.spacing.z == 3);
    }
    SUBCASE("skip_header counts back from the end (MGR_SKIP_HEADER_FLAG)")
    {
        writeText(dir / "a.pim", std::string(77, 'h') + bytes);
        layout.headerFromEnd = true;
        CHECK(readRawVolume(dir / "a.pim", layout).at(0) == 1000);
    }
    SUBCASE("a header of known length")
    {
        writeText(dir / "a.pim", std::string(16, 'h') + bytes);
        layout.headerBytes = 16;
        CHECK(readRawVolume(dir / "a.pim", layout).at(23) == 1023);
    }
    SUBCASE("big-endian")
    {
        std::string swapped = bytes;
        for (std::size_t i = 0; i < swapped.size(); i += 2) std::swap(swapped[i], swapped[i + 1]);
        writeText(dir / "a.raw", swapped);
        layout.byteOrder = ByteOrder::Big;
        CHECK(readRawVolume(dir / "a.raw", layout).at(7) == 1007);
    }
    SUBCASE("interleaved components, float")
    {
        layout.scalar = ScalarType::F32;
        layout.components = 3;
        layout.size = {2, 1, 1};
        const float xyz[6] = {1, 2, 3, 4, 5, 6};
        writeText(dir / "f.raw", std::string(reinterpret_cast<const char*>(xyz), sizeof xyz));
        const Volume v = readRawVolume(dir / "f.raw", layout);
        CHECK(v.at(1, 0) == 4);
        CHECK(v.at(1, 2) == 6);
    }
    SUBCASE("a short file is refused with both sizes")
    {
        writeText(dir / "a.raw", bytes.substr(0, 40));
        CHECK_THROWS_WITH_AS(readRawVolume(dir / "a.raw", layout),
                             doctest::Contains("expected 48 bytes (0 of header + 4 x 3 x 2 x 1 uint16), the file has 40"),
                             IoError);
    }
}

TEST_CASE("runtime/io: a DICOM series folder is sorted by position and keeps its geometry")
{
    TempDir dir;
    Geometry g;
    g.size = {8, 6, 5};
    g.spacing = {0.7, 0.7, 2.0};
    g.origin = {-100, -50, 20};
    Volume v = makeVolume(g, ScalarType::I16, [](int i, int j, int k) { return i + 10 * j + 100 * k - 1000; });
    writeDicomSeries(v, dir / "series");
    const VolumeInfo info = readVolumeInfo(dir / "series");
    CHECK(info.files == 5);
    CHECK(info.format == "DICOM series");
    const Volume r = readVolume(dir / "series");
    checkSameGeometry(r.geometry, v.geometry);
    CHECK(r.at(r.index(3, 2, 4)) == doctest::Approx(3 + 20 + 400 - 1000));
    CHECK(r.units == "HU");
}

namespace {
Volume smallCt(int slices)
{
    Geometry g;
    g.size = {6, 5, slices};
    g.spacing = {0.7, 0.7, 2.0};
    g.origin = {-10, -5, 20};
    return makeVolume(g, ScalarType::I16, [](int i, int j, int k) { return i + 10 * j + 100 * k - 1000; });
}
}  // namespace

TEST_CASE("runtime/io: a folder tree with two series: listed, an error without a choice, picked by UID, description or number")
{
    TempDir dir;
    writeDicomSeries(smallCt(4), dir / "study" / "a", {.uid = "1.2.3.4.1", .description = "T1 axial", .number = 3});
    writeDicomSeries(smallCt(7), dir / "study" / "b" / "deeper", {.uid = "1.2.3.4.2", .description = "CT soft", .number = 7});
    writeText(dir / "study" / "notes.txt", "not DICOM\n");  // skipped, not an error
    writeText(dir / "study" / "a" / "DICM", std::string(200, '\0'));  // zero-filled: skipped

    const auto listing = listDicomSeries(dir / "study");
    REQUIRE(listing.size() == 2);
    CHECK(listing[0].find("#3 1.2.3.4.1 'T1 axial' CT, 4 files, 6 x 5") == 0);
    CHECK(listing[1].find("#7 1.2.3.4.2 'CT soft' CT, 7 files") == 0);

    CHECK_THROWS_WITH_AS(readVolumeInfo(dir / "study"),
                         doctest::Contains("2 DICOM series here; pick one with 'series:'"), IoError);
    CHECK(readVolume(dir / "study", "T1 axial").geometry.size.z == 4);
    CHECK(readVolume(dir / "study", "7").geometry.size.z == 7);
    const Volume b = readVolume(dir / "study", "1.2.3.4.2");
    checkSameGeometry(b.geometry, smallCt(7).geometry);
    CHECK(b.at(b.index(2, 1, 6)) == doctest::Approx(2 + 10 + 600 - 1000));
    CHECK(readVolumeInfo(dir / "study", "CT soft").series.find("1.2.3.4.2") != std::string::npos);
    CHECK_THROWS_WITH_AS(readVolumeInfo(dir / "study", "T2"), doctest::Contains("no DICOM series is 'T2'"), IoError);
    // A folder with one series needs no choice; a file takes none.
    CHECK(readVolumeInfo(dir / "study" / "a").files == 4);
    CHECK_THROWS_WITH_AS(readVolumeInfo(dir / "study" / "notes.txt", "7"), doctest::Contains("this is one file"), IoError);
    CHECK_THROWS_WITH_AS(readVolumeInfo(dir / "study" / "b" / "nothing"), doctest::Contains("no such file"), IoError);
}

TEST_CASE("runtime/io: a gap or two slices at one position in a series are errors that name the files")
{
    TempDir dir;
    writeDicomSeries(smallCt(6), dir / "gap", {.skipSlice = 3});
    CHECK_THROWS_WITH_AS(readVolume(dir / "gap"), doctest::Contains("uneven slice spacing"), IoError);
    CHECK_THROWS_WITH_AS(readVolumeInfo(dir / "gap"), doctest::Contains("'slice998.dcm' and 'slice996.dcm' are 4 mm apart, the series' other slices 2 mm"), IoError);
    CHECK(listDicomSeries(dir / "gap").front().find("not one volume") != std::string::npos);

    // The same series written twice under other names: every position holds two slices.
    writeDicomSeries(smallCt(3), dir / "twice", {.prefix = "a"});
    writeDicomSeries(smallCt(3), dir / "twice", {.prefix = "b"});
    CHECK_THROWS_WITH_AS(readVolumeInfo(dir / "twice"), doctest::Contains("lie at the same position"), IoError);

    // Two slices have one step: nothing to compare, so they read.
    writeDicomSeries(smallCt(2), dir / "two");
    CHECK(readVolumeInfo(dir / "two").geometry.spacing.z == doctest::Approx(2.0));
    CHECK(readVolume(dir / "two").geometry.spacing.z == doctest::Approx(2.0));
}

TEST_CASE("runtime/io: pydicom's DICOMDIR and its folder list the same 13 series, a localizer and a gap are named")
{
    if (!haveSampleData()) {
        MESSAGE("skipped: run tools/fetch-data.sh");
        return;
    }
    const fs::path root = fs::path(MGR_DATA_DIR) / "dicom" / "test_files" / "dicomdirtests";
    CHECK(isDicomdir(root / "DICOMDIR"));
    CHECK_FALSE(isDicomdir(root / "98892003" / "MR2" / "4950"));
    const auto fromDicomdir = listDicomSeries(root / "DICOMDIR");
    const auto fromFolder = listDicomSeries(root);
    CHECK(fromDicomdir.size() == 13);
    CHECK(fromFolder.size() == 13);
    const Volume ct = readVolume(root / "DICOMDIR", "SmartScore - Gated 0.5 sec");
    CHECK(ct.geometry.size == glm::ivec3(16, 16, 5));
    CHECK(ct.geometry.spacing.z == doctest::Approx(2.5));
    CHECK(ct.units == "HU");
    // ITK alone reads 'Routine Brain' with a 68 mm spacing and a warning.
    CHECK_THROWS_WITH_AS(readVolumeInfo(root, "Routine Brain"), doctest::Contains("202.5 mm apart"), IoError);
    CHECK_THROWS_WITH_AS(readVolumeInfo(root, "700"), doctest::Contains("oriented differently"), IoError);
    CHECK_THROWS_WITH_AS(readVolumeInfo(root, "FAST LOCALIZER"), doctest::Contains("several DICOM series are"), IoError);
}

TEST_CASE("runtime/io: real DICOM from pydicom's test files")
{
    if (!haveSampleData()) {
        MESSAGE("skipped: run tools/fetch-data.sh");
        return;
    }
    const fs::path files = fs::path(MGR_DATA_DIR) / "dicom" / "test_files";
    const Volume ct = readVolume(files / "CT_small.dcm");
    CHECK(ct.geometry.size == glm::ivec3(128, 128, 1));
    CHECK(ct.geometry.spacing.x == doctest::Approx(0.661468));
    CHECK(ct.units == "HU");
    CHECK(ct.range[0].min > -1100);
    CHECK(ct.range[0].max < 3100);

    const Volume dose = readVolume(files / "rtdose.dcm");  // multi-frame, scaled, DoseUnits RELATIVE
    CHECK(dose.geometry.size == glm::ivec3(10, 10, 15));
    CHECK(dose.units == "relative");
    CHECK(dose.scalar == ScalarType::F32);
    CHECK(dose.range[0].max == doctest::Approx(1.254).epsilon(1e-3));

    CHECK_THROWS_WITH_AS(readVolume(files / "MR_truncated.dcm"), doctest::Contains("truncated"), IoError);
    // GDCM aborts on this one; MGR must survive and report it.
    CHECK_THROWS_WITH_AS(readVolumeInfo(files / "rtdose_1frame.dcm"), doctest::Contains("aborted"), IoError);
}

TEST_CASE("runtime/io: ch2better.nii.gz is 301 x 370 x 316 at 0.5 mm with NIfTI's LPS direction")
{
    if (!haveSampleData()) {
        MESSAGE("skipped: run tools/fetch-data.sh");
        return;
    }
    const VolumeInfo info = readVolumeInfo(fs::path(MGR_DATA_DIR) / "mricron" / "ch2better.nii.gz");
    CHECK(info.geometry.size == glm::ivec3(301, 370, 316));
    CHECK(info.geometry.spacing.x == doctest::Approx(0.5));
    CHECK(info.geometry.direction[0][0] == doctest::Approx(-1));
    CHECK(info.geometry.direction[1][1] == doctest::Approx(-1));
    CHECK(info.geometry.direction[2][2] == doctest::Approx(1));
}

TEST_CASE("runtime/io: RT dose units: GY is Gy, RELATIVE stays relative, missing or unknown units are errors")
{
    if (!haveSampleData()) {
        MESSAGE("skipped: run tools/fetch-data.sh");
        return;
    }
    const fs::path source = fs::path(MGR_DATA_DIR) / "dicom" / "test_files" / "rtdose.dcm";
    TempDir dir;
    auto withUnits = [&](const char* units) {
        DcmFileFormat file;
        REQUIRE(file.loadFile(source.c_str()).good());
        if (units) file.getDataset()->putAndInsertString(DCM_DoseUnits, units);
        else file.getDataset()->findAndDeleteElement(DCM_DoseUnits);
        const fs::path out = dir / (std::string(units ? units : "none") + ".dcm");
        REQUIRE(file.saveFile(out.c_str()).good());
        return out;
    };
    const Volume gy = readVolume(withUnits("GY"));
    CHECK(gy.units == "Gy");
    CHECK(gy.range[0].max == doctest::Approx(1.254).epsilon(1e-3));  // DoseGridScaling applies to both
    CHECK(readVolumeInfo(withUnits("RELATIVE")).units == "relative");
    CHECK_THROWS_WITH_AS(readVolumeInfo(withUnits("CGY")), doctest::Contains("units 'CGY'"), IoError);
    CHECK_THROWS_WITH_AS(readVolumeInfo(withUnits(nullptr)), doctest::Contains("without DoseUnits (3004,0002)"), IoError);
}

TEST_CASE("runtime/io: a MetaImage slice-file pattern is refused before MetaIO hands it to printf")
{
    TempDir dir;
    auto header = [&](const std::string& dataFile) {
        writeText(dir / "v.mha", "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\nElementDataFile = " +
                                     dataFile + "\n");
        return dir / "v.mha";
    };
    // Slice-file patterns, whose conversions would read or write through arguments snprintf
    // does not have (%s, %n), or format one it has (%d): MGR reads none of them.
    for (const char* bad : {"slice%s.raw 1 2 1", "slice%n.raw 1 2 1", "slice%d%d.raw 1 2 1", "slice%d.raw 1 2 1", "%f 1 2 1"}) {
        CAPTURE(bad);
        try {
            readVolume(header(bad));
            FAIL("read a header with ElementDataFile = " << bad);
        } catch (const IoError& e) {
            CHECK(std::string(e.what()).find("printf") != std::string::npos);
            CHECK(std::string(e.what()).find(":5:") != std::string::npos);  // the header's line
        }
    }
    // A key without its '=' (MetaIO would read the value on from the next lines).
    writeText(dir / "w.mha", "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\nElementDataFile\n%s%s%s\n");
    CHECK_THROWS_AS(readVolume(dir / "w.mha"), IoError);
    // The fuzzer's finding (tests/fuzz/corpus/volume_header/metaio_printf_pattern) as a .mha.
    fs::copy_file(fs::path(MGR_SOURCE_DIR) / "tests" / "fuzz" / "corpus" / "volume_header" / "metaio_printf_pattern", dir / "found.mha");
    CHECK_THROWS_AS(readVolume(dir / "found.mha"), IoError);
}

TEST_CASE("runtime/io: NRRD sizes and dimension are whole numbers before teem reads them")
{
    TempDir dir;
    auto nhdr = [&](const std::string& fields) {
        writeText(dir / "v.nhdr", "NRRD0004\ntype: short\n" + fields + "encoding: raw\nendian: little\ndata file: v.raw\n");
        return dir / "v.nhdr";
    };
    writeText(dir / "v.raw", std::string(7 * 6 * 5 * 2, '\0'));
    CHECK(readVolumeInfo(nhdr("dimension: 3\nsizes: 7 6 5\n")).geometry.size == glm::ivec3(7, 6, 5));
    const std::vector<std::pair<std::string, std::string>> bad = {
        {"dimension: 3\nsizes: 7 6?0 5\n", "v.nhdr':4: sizes '7 6?0 5': '6?0' is not a whole number"},
        {"dimension: 3\nsizes: 7 6 1nan5\n", "'1nan5' is not a whole number"},
        {"dimension: 3\nsizes: 7 6 5.0\n", "'5.0' is not a whole number"},
        {"dimension: 3\nsizes: 7 -6 5\n", "'-6' is not a whole number"},
        {"dimension: 3\nsizes: 7 6\n", "gives 2 sizes for dimension 3"},
        {"dimension: 3\nsizes: 7 6 5 1\n", "gives 4 sizes for dimension 3"},
        {"dimension: 3x\nsizes: 7 6 5\n", "v.nhdr':3: dimension '3x' is not a whole number from 1 to 16"},
        {"dimension: 40\nsizes: 7 6 5\n", "dimension '40'"},
        {"DIMENSION: 3\nSizes: 7 6 x\n", "'x' is not a whole number"},  // teem reads field names in any case
    };
    for (const auto& item : bad) {
        const std::string& fields = item.first;  // not a structured binding: CAPTURE is a lambda (clang 14)
        CAPTURE(fields);
        CHECK_THROWS_WITH_AS(readVolumeInfo(nhdr(fields)), doctest::Contains(item.second.c_str()), IoError);
    }
    // A field name in another case still locates the voxels: a cut file is named as truncated.
    writeText(dir / "c.nhdr", "NRRD0004\ntype: short\ndimension: 3\nsizes: 7 6 5\nEncodIng: raw\nendian: little\nDataFile: c.raw\n");
    writeText(dir / "c.raw", std::string(100, '\0'));
    CHECK_THROWS_WITH_AS(readVolumeInfo(dir / "c.nhdr"), doctest::Contains("c.raw': truncated: expected 420 bytes"), IoError);
    // The fuzzer's input (tests/fuzz/corpus/volume_header/nrrd_sscanf_sizes).
    fs::copy_file(fs::path(MGR_SOURCE_DIR) / "tests" / "fuzz" / "corpus" / "volume_header" / "nrrd_sscanf_sizes", dir / "found.nhdr");
    CHECK_THROWS_WITH_AS(readVolume(dir / "found.nhdr"), doctest::Contains(":5: sizes '100000 1000?00 1nan00000'"), IoError);
}
