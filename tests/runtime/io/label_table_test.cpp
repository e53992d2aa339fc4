#include <doctest/doctest.h>

#include "runtime/io/label_table.h"
#include "runtime/engine/scene_error.h"
#include "tests/support/harness.h"

using namespace mgr;
using namespace mgr::test;

TEST_CASE("runtime/io/label_table: AAL, Slicer and ITK-SNAP lines")
{
    TempDir dir;
    writeText(dir / "t.txt",
              "# comment\r\n"
              "1 Precentral_L 2001\r\n"
              "2\tCaudate_R\n"
              "3 liver 0.8 0.2 0.1 1\n"
              "4 spleen 255 0 0\n"
              "    5   0  255  0  1  1  1  \"left kidney\"\n");
    const LabelTable t = readLabelTable(dir / "t.txt");
    REQUIRE(t.entries.size() == 5);
    CHECK(t.find(1)->name == "Precentral_L");
    CHECK(t.find(1)->code == 2001);
    CHECK(t.find(2)->name == "Caudate_R");
    CHECK(t.find(3)->color.r == doctest::Approx(0.8f));
    CHECK(t.find(4)->color.r == doctest::Approx(1.0f));  // 0-255 scaled
    CHECK(t.find(5)->name == "left kidney");
    CHECK(t.find(5)->color.g == doctest::Approx(1.0f));
    CHECK(t.find(9) == nullptr);
}

TEST_CASE("runtime/io/label_table: a broken line and a repeated value name their line")
{
    TempDir dir;
    writeText(dir / "bad.txt", "1 a\nx b\n");
    CHECK_THROWS_WITH_AS(readLabelTable(dir / "bad.txt"), doctest::Contains("bad.txt':2:"), IoError);
    writeText(dir / "twice.txt", "1 a\n1 b\n");
    CHECK_THROWS_WITH_AS(readLabelTable(dir / "twice.txt"), doctest::Contains("label 1 is listed twice"), IoError);
}

TEST_CASE("runtime/io/label_table: mricron .lut files are planar: 256 reds, greens, blues")
{
    TempDir dir;
    std::string bytes(768, '\0');
    for (int i = 0; i < 256; ++i) {
        bytes[static_cast<size_t>(i)] = static_cast<char>(255);     // red: full
        bytes[static_cast<size_t>(256 + i)] = static_cast<char>(i);  // green: a ramp
    }
    writeText(dir / "redyell.lut", bytes);
    const ColorLut lut = readColorLut(dir / "redyell.lut");
    CHECK(lut[0] == glm::vec3(1, 0, 0));
    CHECK(lut[255] == glm::vec3(1, 1, 0));
    CHECK(lut[128].g == doctest::Approx(128 / 255.0f));
    LabelTable table;
    table.entries.push_back({128, "x", glm::vec4(0), std::nullopt});
    applyLut(table, lut);
    CHECK(table.entries[0].color.g == doctest::Approx(128 / 255.0f));
    writeText(dir / "short.lut", bytes.substr(0, 700));
    CHECK_THROWS_AS(readColorLut(dir / "short.lut"), IoError);
}

TEST_CASE("runtime/io/label_table: the AAL atlas' own table and lut")
{
    if (!haveSampleData()) {
        MESSAGE("skipped: run tools/fetch-data.sh");
        return;
    }
    const std::filesystem::path dir = std::filesystem::path(MGR_DATA_DIR) / "mricron";
    LabelTable t = readLabelTable(dir / "aal.nii.txt");
    CHECK(t.entries.size() == 116);
    CHECK(t.find(71)->name.rfind("Caudate", 0) == 0);
    applyLut(t, readColorLut(dir / "aal.nii.lut"));
    // Left and right halves of a structure share their color in AAL's lut.
    CHECK(t.find(71)->color == t.find(72)->color);
}

TEST_CASE("runtime/io/label_table: values and codes beyond an int are errors at their line (found by fuzzing)")
{
    TempDir dir;
    for (const std::string line : {"2222222222222222222 far", "1 a 1e300", "1.5 half", "nan x", "   3e40 0 0 0 1 1 1 \"big\""}) {
        CAPTURE(line);
        writeText(dir / "t.txt", "1 ok\n" + line + "\n");
        try {
            const LabelTable t = readLabelTable(dir / "t.txt");
            FAIL("no error for: " << line);
        } catch (const IoError& e) {
            CHECK(std::string(e.what()).find("t.txt':2:") != std::string::npos);
        }
    }
    writeText(dir / "t.txt", "1e3 thousand 7\n");
    CHECK(readLabelTable(dir / "t.txt").find(1000)->code == 7);
}
