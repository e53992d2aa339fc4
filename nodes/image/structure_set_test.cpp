#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcuid.h>

#include "runtime/io/rt_structure.h"
#include "tests/support/harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {

struct TestRoi {
    int number;
    std::string name;
    std::string color;                      // "255\\0\\0", or empty
    std::vector<std::vector<glm::dvec3>> closed;
    std::vector<glm::dvec3> points;         // POINT contours
};

std::string numbers(const std::vector<glm::dvec3>& points)
{
    std::ostringstream out;
    for (std::size_t i = 0; i < points.size(); ++i)
        out << (i ? "\\" : "") << points[i].x << "\\" << points[i].y << "\\" << points[i].z;
    return out.str();
}

void addContour(DcmItem& roi, const char* type, const std::vector<glm::dvec3>& points)
{
    DcmItem* c = nullptr;
    roi.findOrCreateSequenceItem(DCM_ContourSequence, c, -2);
    c->putAndInsertString(DCM_ContourGeometricType, type);
    c->putAndInsertString(DCM_NumberOfContourPoints, std::to_string(points.size()).c_str());
    c->putAndInsertString(DCM_ContourData, numbers(points).c_str());
}

// An RT Structure Set as a planning system writes one, through DCMTK itself.
void writeStructureSet(const std::filesystem::path& file, const std::vector<TestRoi>& rois)
{
    DcmFileFormat dicom;
    DcmDataset* ds = dicom.getDataset();
    ds->putAndInsertString(DCM_SOPClassUID, UID_RTStructureSetStorage);
    ds->putAndInsertString(DCM_SOPInstanceUID, "1.2.826.0.1.3680043.2.1125.1.1");
    ds->putAndInsertString(DCM_Modality, "RTSTRUCT");
    ds->putAndInsertString(DCM_StructureSetLabel, "phantom plan");
    for (const auto& r : rois) {
        DcmItem* roi = nullptr;
        ds->findOrCreateSequenceItem(DCM_StructureSetROISequence, roi, -2);
        roi->putAndInsertString(DCM_ROINumber, std::to_string(r.number).c_str());
        roi->putAndInsertString(DCM_ROIName, r.name.c_str());
        DcmItem* contours = nullptr;
        ds->findOrCreateSequenceItem(DCM_ROIContourSequence, contours, -2);
        contours->putAndInsertString(DCM_ReferencedROINumber, std::to_string(r.number).c_str());
        if (!r.color.empty()) contours->putAndInsertString(DCM_ROIDisplayColor, r.color.c_str());
        for (const auto& c : r.closed) addContour(*contours, "CLOSED_PLANAR", c);
        for (const auto& p : r.points) addContour(*contours, "POINT", {p});
    }
    REQUIRE(dicom.saveFile(file.c_str(), EXS_LittleEndianExplicit).good());
}

std::vector<glm::dvec3> circle(glm::dvec3 centre, double radius, int n, bool clockwise = false)
{
    std::vector<glm::dvec3> out;
    for (int i = 0; i < n; ++i) {
        const double a = 2 * std::numbers::pi * i / n * (clockwise ? -1 : 1);
        out.push_back(centre + radius * glm::dvec3(std::cos(a), std::sin(a), 0));
    }
    return out;
}

std::vector<glm::dvec3> square(double half, double z)
{
    return {{-half, -half, z}, {half, -half, z}, {half, half, z}, {-half, half, z}};
}

// Body: a 48 mm square on planes z = 0, 2, ..., 20. Ring: a disc of radius 10 with a hole of
// radius 4 on z = 4, 6, ..., 12. Iso: a point.
std::vector<TestRoi> phantomRois()
{
    TestRoi body{1, "Body", "", {}, {}}, ring{7, "Ring", "255\\0\\0", {}, {}}, iso{3, "Iso", "0\\255\\0", {}, {{0, 0, 8}}};
    for (int z = 0; z <= 20; z += 2) body.closed.push_back(square(24, z));
    for (int z = 4; z <= 12; z += 2) {
        ring.closed.push_back(circle({0, 0, z}, 10, 90));
        ring.closed.push_back(circle({0, 0, z}, 4, 40, true));
    }
    return {body, ring, iso};
}

// 1 mm voxels over x, y in [-30, 29], z in [-5, 24].
Geometry referenceGrid()
{
    Geometry g;
    g.size = {60, 60, 30};
    g.origin = {-30, -30, -5};
    return g;
}

struct Made {
    TempDir dir;
    std::unique_ptr<SceneFixture> scene;
};

std::unique_ptr<Made> make(const std::string& nodes, const Geometry& grid = referenceGrid())
{
    auto m = std::make_unique<Made>();
    writeStructureSet(m->dir / "rs.dcm", phantomRois());
    writeVolumeFile(m->dir / "ct.nrrd", grid, ScalarType::I16, [](int, int, int) { return 0; });
    writeText(m->dir / "s.yaml", "mgr: 1\nnodes:\n  ct: {type: image.volume, file: ct.nrrd}\n" + nodes);
    m->scene = loadFile(m->dir / "s.yaml");
    return m;
}

int labelAt(const Labels& l, glm::dvec3 world)
{
    const glm::dvec3 i = glm::round(l.geometry.worldToIndex(world));
    return static_cast<int>(l.at(l.index(static_cast<int>(i.x), static_cast<int>(i.y), static_cast<int>(i.z))));
}

std::size_t countOf(const Labels& l, int value)
{
    for (const auto& [v, n] : l.histogram())
        if (v == value) return n;
    return 0;
}

}  // namespace

TEST_CASE("nodes/image.structure_set: ROIs fill their contours, holes stay open, the smaller ROI wins")
{
    auto m = make("  rs: {type: image.structure_set, file: rs.dcm, reference: ct}\n");
    auto l = m->scene->evaluateAs<Labels>("rs");
    CHECK(l->geometry.sameGrid(referenceGrid()));
    CHECK(labelAt(*l, {7, 0, 8}) == 7);    // in the ring, inside the body: the ring
    CHECK(labelAt(*l, {0, 0, 8}) == 1);    // the ring's hole: the body shows through
    CHECK(labelAt(*l, {20, -20, 8}) == 1);
    CHECK(labelAt(*l, {27, 0, 8}) == 0);   // outside the body
    CHECK(labelAt(*l, {0, 0, -3}) == 0);
    // Each plane is a slab half way to its neighbours (1 mm here): z = 3 belongs to the plane at 4, z = 2 not.
    CHECK(labelAt(*l, {7, 0, 3}) == 7);
    CHECK(labelAt(*l, {7, 0, 2}) == 1);
    CHECK(labelAt(*l, {7, 0, 13}) == 7);
    CHECK(labelAt(*l, {7, 0, 14}) == 1);
    CHECK(labelAt(*l, {0, 0, 21}) == 1);
    CHECK(labelAt(*l, {0, 0, 22}) == 0);
    // Areas: the annulus on 11 slices (z = 3..13), the square on 23 (z = -1..21) less the ring.
    const double annulus = std::numbers::pi * (10 * 10 - 4 * 4);
    CHECK(countOf(*l, 7) == doctest::Approx(annulus * 11).epsilon(0.03));
    CHECK(countOf(*l, 1) == doctest::Approx(48.0 * 48.0 * 23 - annulus * 11).epsilon(0.03));
    CHECK(countOf(*l, 3) == 0);  // the point ROI has no area
    REQUIRE(l->table.entries.size() == 2);
    CHECK(l->table.find(7)->name == "Ring");
    CHECK(l->table.find(7)->color == glm::vec4(1, 0, 0, 1));
    CHECK(l->table.find(1)->name == "Body");
}

TEST_CASE("nodes/image.structure_set: named ROIs only, a grid stacked along another axis fills the same voxels")
{
    Geometry sagittal;  // index i runs along world z, k along world x
    sagittal.size = {30, 60, 60};
    sagittal.origin = {-30, -30, -5};
    sagittal.direction = glm::dmat3(glm::dvec3(0, 0, 1), glm::dvec3(0, 1, 0), glm::dvec3(1, 0, 0));
    auto m = make("  rs: {type: image.structure_set, file: rs.dcm, reference: ct, rois: [Ring]}\n", sagittal);
    auto l = m->scene->evaluateAs<Labels>("rs");
    CHECK(labelAt(*l, {7, 0, 8}) == 7);
    CHECK(labelAt(*l, {0, 0, 8}) == 0);
    CHECK(labelAt(*l, {20, -20, 8}) == 0);  // the body was not asked for
    CHECK(countOf(*l, 7) == doctest::Approx(std::numbers::pi * 84 * 11).epsilon(0.03));
    CHECK(l->table.entries.size() == 1);
}

TEST_CASE("nodes/image.structure_set: a transform moves the contours before filling")
{
    auto m = make("  rs: {type: image.structure_set, file: rs.dcm, reference: ct, rois: [Ring], transform: {translate: [5, 0, 0]}}\n");
    auto l = m->scene->evaluateAs<Labels>("rs");
    CHECK(labelAt(*l, {5, 0, 8}) == 0);    // the hole moved here
    CHECK(labelAt(*l, {12, 0, 8}) == 7);
    CHECK(labelAt(*l, {-7, 0, 8}) == 0);
}

// The message of the first error, at loading (validation and checks) or at evaluation.
std::string errorOf(const std::string& nodes, const Geometry& grid = referenceGrid())
{
    try {
        make(nodes, grid)->scene->evaluate("rs");
    } catch (const SceneError& e) {
        return e.what();
    }
    return "";
}

TEST_CASE("nodes/image.structure_set: bad ROIs, files and grids are errors at their lines")
{
    const std::string iso = errorOf("  rs: {type: image.structure_set, file: rs.dcm, reference: ct,\n        rois: [Ring, Iso]}\n");
    CHECK(iso.find("s.yaml:5:") != std::string::npos);
    CHECK(iso.find("ROI 'Iso' has no closed contours (only 1 point or open ones)") != std::string::npos);
    CHECK(errorOf("  rs: {type: image.structure_set, file: rs.dcm, reference: ct, rois: [Liver]}\n").find(
              "no ROI named 'Liver' (it has 'Body', 'Ring', 'Iso')") != std::string::npos);

    Geometry far = referenceGrid();
    far.origin = {500, 0, 0};
    CHECK(errorOf("  rs: {type: image.structure_set, file: rs.dcm, reference: ct}\n", far)
              .find("no contour of the structure set falls on the grid of 'ct'") != std::string::npos);
    Geometry tilted = referenceGrid();
    const double a = 0.3;
    tilted.direction = glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, std::cos(a), std::sin(a)), glm::dvec3(0, -std::sin(a), std::cos(a)));
    const std::string oblique = errorOf("  rs: {type: image.structure_set, file: rs.dcm, reference: ct}\n", tilted);
    CHECK(oblique.find("ROI 'Body': contour 1 is not in a slice plane of the reference grid") != std::string::npos);

    CHECK(errorOf("  rs: {type: image.structure_set, file: ct.nrrd, reference: ct}\n").find("not a DICOM file") != std::string::npos);
    // A cut file, and a DICOM of another modality.
    TempDir dir;
    writeStructureSet(dir / "rs.dcm", phantomRois());
    std::ifstream in(dir / "rs.dcm", std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (const std::size_t keep : {bytes.size() * 2 / 3, bytes.size() - 7, std::size_t(140)}) {
        CAPTURE(keep);
        writeText(dir / "cut.dcm", bytes.substr(0, keep));
        CHECK_THROWS_WITH_AS(readStructureSet(dir / "cut.dcm"), doctest::Contains("cut.dcm"), IoError);
    }
    if (haveSampleData()) {
        const auto ct = std::filesystem::path(MGR_DATA_DIR) / "dicom" / "test_files" / "CT_small.dcm";
        CHECK_THROWS_WITH_AS(readStructureSet(ct), doctest::Contains("a DICOM CT, not an RT Structure Set"), IoError);
    }
}

TEST_CASE("nodes/image.structure_set: pydicom's rtstruct.dcm: the patient outline, two isocentre points")
{
    if (!haveSampleData()) {
        MESSAGE("skipped: run tools/fetch-data.sh");
        return;
    }
    const auto file = std::filesystem::path(MGR_DATA_DIR) / "dicom" / "test_files" / "rtstruct.dcm";
    const RtStructureSet set = readStructureSet(file);
    REQUIRE(set.rois.size() == 3);
    CHECK(set.rois[0].name == "patient");
    CHECK(set.rois[0].contours.size() == 3);
    CHECK(set.rois[0].color == glm::vec3(220, 160, 120) / 255.0f);
    CHECK(set.rois[1].name == "Isocenter 1");
    CHECK(set.rois[1].contours.empty());
    CHECK(set.rois[1].otherContours == 1);

    TempDir dir;
    Geometry g;  // 10 mm voxels over the outline, slices at its planes z = -200, -190, -180
    g.size = {44, 34, 3};
    g.spacing = {10, 10, 10};
    g.origin = {-215, -165, -200};
    writeVolumeFile(dir / "ref.nrrd", g, ScalarType::U8, [](int, int, int) { return 0; });
    writeText(dir / "s.yaml", "mgr: 1\nnodes:\n  ref: {type: image.labels, file: ref.nrrd}\n"
                              "  rs: {type: image.structure_set, file: " + file.string() + ", reference: ref}\n");
    auto l = loadFile(dir / "s.yaml")->evaluateAs<Labels>("rs");
    CHECK(l->table.entries.size() == 1);
    CHECK(labelAt(*l, {0, -100, -200}) == 1);
    CHECK(countOf(*l, 1) > 100);
}
