#include <doctest/doctest.h>

#include "runtime/io/volume_io.h"
#include "tests/support/dicom_series.h"
#include "tests/support/harness.h"

using namespace mgr;
using namespace mgr::test;

TEST_CASE("nodes/image.volume: reads a file with its geometry and the scene's window")
{
    TempDir dir;
    Geometry g;
    g.size = {5, 4, 3};
    g.spacing = {0.5, 0.5, 2};
    g.origin = {10, 20, 30};
    writeVolumeFile(dir / "ct.nii.gz", g, ScalarType::I16, [](int i, int, int k) { return -1000 + 100 * i + k; });
    writeText(dir / "s.yaml", "mgr: 1\nnodes:\n  ct: {type: image.volume, file: ct.nii.gz, window: {center: 40, width: 400}, units: HU}\n");
    auto f = loadFile(dir / "s.yaml");
    auto ct = f->evaluateAs<Volume>("ct");
    CHECK(ct->scalar == ScalarType::I16);
    CHECK(ct->geometry.origin.y == doctest::Approx(20));
    CHECK(ct->window->center == doctest::Approx(40));
    CHECK(ct->units == "HU");
    CHECK(ct->sampleNearest({10 + 0.5 * 3, 20, 30 + 2 * 2}) == doctest::Approx(-1000 + 300 + 2));
}

TEST_CASE("nodes/image.volume: raw files with size, type, spacing, origin and skip_header")
{
    TempDir dir;
    std::string bytes(64, '#');  // a header the seed's loader would skip by counting back from the end
    for (int i = 0; i < 2 * 2 * 2; ++i) {
        const float v = static_cast<float>(i) * 1.5f;
        bytes.append(reinterpret_cast<const char*>(&v), sizeof v);
    }
    writeText(dir / "dose.pim", bytes);
    writeText(dir / "s.yaml", "mgr: 1\nnodes:\n  dose:\n    type: image.volume\n    file: dose.pim\n"
                              "    raw: {size: [2, 2, 2], type: f32, spacing: [1, 1, 3], origin: [0.3, 0.3, 0.3], skip_header: true}\n");
    auto f = loadFile(dir / "s.yaml");
    auto dose = f->evaluateAs<Volume>("dose");
    CHECK(dose->at(7) == doctest::Approx(10.5));
    CHECK(dose->geometry.spacing.z == doctest::Approx(3));
    CHECK(dose->geometry.origin.x == doctest::Approx(0.3));
}

TEST_CASE("nodes/image.volume: a truncated raw file is an error at the file line")
{
    TempDir dir;
    writeText(dir / "short.raw", std::string(10, '\0'));
    const SceneError e = expectSceneError("mgr: 1\nnodes:\n  ct:\n    type: image.volume\n    file: " +
                                          (dir / "short.raw").string() + "\n    raw: {size: [4, 4, 4], type: i16}\n");
    CHECK(e.nodeId() == "ct");
    CHECK(e.field() == "file");
    CHECK(e.line() == 5);
    CHECK(e.message().find("expected 128 bytes") != std::string::npos);
}

TEST_CASE("nodes/image.volume: the cranium CT is 256 x 256 x 108 at 0.957 mm, in HU")
{
    if (!haveSampleData()) {
        MESSAGE("skipped: run tools/fetch-data.sh");
        return;
    }
    auto f = loadFile(std::filesystem::path(MGR_SOURCE_DIR) / "scenes" / "ct_head.yaml");
    auto ct = f->evaluateAs<Volume>("ct");
    CHECK(ct->geometry.size == glm::ivec3(256, 256, 108));
    CHECK(ct->geometry.spacing.x == doctest::Approx(0.957).epsilon(1e-3));
    CHECK(ct->geometry.spacing.z == doctest::Approx(1.5));
    CHECK(ct->units == "HU");
    CHECK(ct->range[0].min == doctest::Approx(-1024));  // air, as scanners store it
    CHECK(ct->range[0].max > 1500);                      // cortical bone and teeth
    CHECK(ct->range[0].max < 3072);
}

TEST_CASE("nodes/image.volume: 'series' picks one DICOM series of a folder, without it, several are an error")
{
    TempDir dir;
    Geometry g;
    g.size = {4, 4, 3};
    g.spacing = {1, 1, 2};
    for (int n : {1, 2}) {
        const Volume v = makeVolume(g, ScalarType::I16, [n](int i, int, int) { return 100 * n + i; });
        writeDicomSeries(v, dir / "study" / std::to_string(n),
                         {.uid = "1.2.3." + std::to_string(n), .description = "series " + std::to_string(n), .number = n});
    }
    const std::string head = "mgr: 1\nnodes:\n  ct:\n    type: image.volume\n    file: " + (dir / "study").string() + "\n";
    writeText(dir / "s.yaml", head + "    series: series 2\n");
    CHECK(loadFile(dir / "s.yaml")->evaluateAs<Volume>("ct")->range[0].min == doctest::Approx(200));
    const SceneError none = expectSceneError(head);
    CHECK(none.field() == "file");
    CHECK(none.line() == 5);
    CHECK(none.message().find("2 DICOM series here") != std::string::npos);
    const SceneError wrong = expectSceneError(head + "    series: '3'\n");
    CHECK(wrong.field() == "series");
    CHECK(wrong.line() == 6);
    CHECK(wrong.message().find("#2 1.2.3.2 'series 2'") != std::string::npos);
}
