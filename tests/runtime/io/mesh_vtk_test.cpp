// VTK polydata (.vtk legacy, .vtp XML): files written by VTK 9.1's own writers in every mode
// (tests/runtime/io/vtk/make_fixtures.py), checked against what VTK reads back from them
// (expected.txt), and malformed files.
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>

#include "runtime/engine/scene_error.h"
#include "runtime/io/mesh_io.h"
#include "tests/support/harness.h"

using namespace mgr;
using namespace mgr::test;
namespace fs = std::filesystem;

namespace {

const fs::path kFixtures = fs::path(MGR_TEST_DIR) / "runtime" / "io" / "vtk";

struct Expected {
    std::string file;
    std::size_t points = 0, triangles = 0;
    glm::vec3 min{0}, max{0};
    double volume = 0;  // vtkMassProperties'
};

std::vector<Expected> expected()
{
    std::ifstream in(kFixtures / "expected.txt");
    std::vector<Expected> out;
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream words(line);
        Expected e;
        words >> e.file >> e.points >> e.triangles >> e.min.x >> e.max.x >> e.min.y >> e.max.y >> e.min.z >> e.max.z >> e.volume;
        out.push_back(e);
    }
    return out;
}

std::string fixture(const std::string& name)
{
    std::ifstream in(kFixtures / name, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

TEST_CASE("runtime/io/vtk: every file VTK 9.1 wrote reads as VTK reads it: points, triangles, bounds, outward winding and normals")
{
    const auto files = expected();
    REQUIRE(files.size() >= 15);
    const Mesh reference = readMesh(kFixtures / "sphere-42-ascii.vtk");
    for (const Expected& e : files) {
        CAPTURE(e.file);
        const Mesh m = readMesh(kFixtures / e.file);
        CHECK(m.positions.size() == e.points);
        CHECK(m.triangles.size() == e.triangles);
        const bool ras = e.file.find("ras") != std::string::npos;  // VTK ignores the tag, MGR turns RAS into LPS
        const glm::vec3 min = ras ? glm::vec3{-e.max.x, -e.max.y, e.min.z} : e.min;
        const glm::vec3 max = ras ? glm::vec3{-e.min.x, -e.min.y, e.max.z} : e.max;
        for (int k = 0; k < 3; ++k) {
            CHECK(m.boundsMin()[k] == doctest::Approx(min[k]).epsilon(1e-4));
            CHECK(m.boundsMax()[k] == doctest::Approx(max[k]).epsilon(1e-4));
        }
        REQUIRE(e.volume > 400);
        CHECK(m.volume() == doctest::Approx(e.volume).epsilon(1e-5));  // VTK's volume, positive: wound outward
        REQUIRE(m.normals.size() == m.positions.size());
        const glm::vec3 centre = (m.boundsMin() + m.boundsMax()) * 0.5f;
        std::size_t outward = 0;
        for (std::size_t i = 0; i < m.positions.size(); ++i)
            outward += glm::dot(m.normals[i], m.positions[i] - centre) > 0 && std::abs(glm::length(m.normals[i]) - 1) < 1e-4;
        CHECK(outward == m.positions.size());
        if (!ras && m.positions.size() == reference.positions.size())
            for (std::size_t i = 0; i < m.positions.size(); ++i) CHECK(glm::length(m.positions[i] - reference.positions[i]) < 1e-4f);
    }
}

TEST_CASE("runtime/io/vtk: strips keep the strip's winding, the file's normals are used, not recomputed")
{
    const Mesh strips = readMesh(kFixtures / "strips-51-binary.vtk");
    const Mesh polygons = readMesh(kFixtures / "sphere-51-binary.vtk");
    CHECK(strips.triangles.size() == polygons.triangles.size());
    CHECK(strips.volume() == doctest::Approx(polygons.volume()).epsilon(1e-5));
    // VTK's sphere normals are the exact radial directions; face averages would differ a little.
    TempDir dir;
    std::string text = fixture("sphere-42-ascii.vtk");
    writeText(dir / "no-normals.vtk", text.substr(0, text.find("POINT_DATA")));
    const Mesh bare = readMesh(dir / "no-normals.vtk");
    const Mesh withNormals = readMesh(kFixtures / "sphere-42-ascii.vtk");
    REQUIRE(bare.normals.size() == withNormals.normals.size());
    double largest = 0;
    for (std::size_t i = 0; i < bare.normals.size(); ++i) {
        const glm::vec3 radial = glm::normalize(withNormals.positions[i] - glm::vec3(10, -20, 30));
        CHECK(glm::length(withNormals.normals[i] - radial) < 1e-4f);
        largest = std::max<double>(largest, glm::length(bare.normals[i] - radial));
    }
    CHECK(largest > 1e-3);
}

TEST_CASE("runtime/io/vtk: hand-written legacy files: FIELD data, SCALARS, METADATA, lines beside polygons, several cell sections")
{
    TempDir dir;
    writeText(dir / "mixed.vtk",
              "# vtk DataFile Version 3.0\n"
              "hand written\n"
              "ASCII\n"
              "DATASET POLYDATA\n"
              "FIELD FieldData 1\n"
              "TimeValue 1 1 double\n"
              "2.5\n"
              "POINTS 5 double\n"
              "0 0 0  1 0 0  0 1 0  0 0 1  1 1 1\n"
              "METADATA\n"
              "INFORMATION 0\n"
              "\n"
              "LINES 1 3\n"
              "2 0 4\n"
              "POLYGONS 2 8\n"
              "3 0 2 1\n"
              "3 0 1 3\n"
              "TRIANGLE_STRIPS 1 4\n"
              "3 0 3 2\n"
              "POLYGONS 1 4\n"
              "3 1 2 3\n"
              "POINT_DATA 5\n"
              "SCALARS dist float 2\n"
              "LOOKUP_TABLE default\n"
              "0 0 1 1 2 2 3 3 4 4\n"
              "VECTORS v float\n"
              "0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\n"
              "CELL_DATA 5\n"
              "SCALARS id int\n"
              "LOOKUP_TABLE default\n"
              "0 1 2 3 4\n");
    const Mesh m = readMesh(dir / "mixed.vtk");
    CHECK(m.positions.size() == 5);
    CHECK(m.triangles.size() == 4);
    CHECK(m.volume() == doctest::Approx(1.0 / 6.0));  // the tetrahedron, wound outward
    CHECK(m.normals.size() == 5);
}

TEST_CASE("runtime/io/vtk: malformed and unsupported files are errors naming the file and line, never a crash")
{
    TempDir dir;
    const std::string header = "# vtk DataFile Version 4.2\nt\nASCII\nDATASET POLYDATA\n";
    const std::string points = "POINTS 3 float\n0 0 0 1 0 0 0 1 0\n";
    struct Case {
        const char* name;
        std::string text;
        const char* message;
    };
    const std::string binary = fixture("sphere-42-binary.vtk");
    const std::string zlib = fixture("sphere-binary-zlib.vtp");
    const std::string raw = fixture("sphere-appended-raw-zlib.vtp");
    std::string zlibBroken = zlib;  // the first array's compressed bytes, past its header, overwritten
    const std::size_t data = zlibBroken.find('>', zlibBroken.find("format=\"binary\"")) + 1;
    std::fill_n(zlibBroken.begin() + static_cast<long>(zlibBroken.find_first_not_of(" \n", data)) + 40, 24, 'A');
    const std::vector<Case> cases{
        {"empty.vtk", "", "'# vtk DataFile Version X.Y'"},
        {"oneline.vtk", "# vtk DataFile Version 4.2", "expected ASCII or BINARY"},  // found by fuzzing: read past the end
        {"noencoding.vtk", "# vtk DataFile Version 4.2\ntitle", "expected ASCII or BINARY"},
        {"grid.vtk", "# vtk DataFile Version 4.2\nt\nASCII\nDATASET UNSTRUCTURED_GRID\n", ":4: is a VTK UNSTRUCTURED_GRID dataset"},
        {"encoding.vtk", "# vtk DataFile Version 4.2\nt\nTEXT\n", ":3: expected ASCII or BINARY"},
        {"huge.vtk", header + "POINTS 999999999999 float\n0 0 0\n", ":5: declares 2999999999997 values, more than"},
        {"negative.vtk", header + "POINTS -3 float\n", ":5: expected a point count"},
        {"word.vtk", header + "POINTS 3 float\n0 0 x 1 0 0 0 1 0\n", ":5: expected a number, got 'x'"},
        {"short.vtk", header + "POINTS 3 float\n0 0 0 1 0 0 0 1\n", "ends before all its values"},
        {"type.vtk", header + "POINTS 3 string\n", "type 'string' is not read"},
        {"index.vtk", header + points + "POLYGONS 1 4\n3 0 1 7\n", "refers to point 7; there are 3"},
        {"cellsize.vtk", header + points + "POLYGONS 1 4\n9 0 1 2\n", "a cell's size runs past the section"},
        {"fewcells.vtk", header + points + "POLYGONS 2 4\n3 0 1 2\n", "which hold fewer"},
        {"offsets.vtk", "# vtk DataFile Version 5.1\nt\nASCII\nDATASET POLYDATA\n" + points +
                            "POLYGONS 2 3\nOFFSETS vtktypeint64\n0 3\nCONNECTIVITY vtktypeint64\n0 1 9\n", "refers to point 9"},
        {"backwards.vtk", "# vtk DataFile Version 5.1\nt\nASCII\nDATASET POLYDATA\n" + points +
                              "POLYGONS 3 3\nOFFSETS vtktypeint64\n0 3 1\nCONNECTIVITY vtktypeint64\n0 1 2\n", "offsets run backwards"},
        {"nooffsets.vtk", "# vtk DataFile Version 5.1\nt\nASCII\nDATASET POLYDATA\n" + points + "POLYGONS 2 3\n0 1 2\n", "expected OFFSETS"},
        {"lines.vtk", header + points + "LINES 1 3\n2 0 1\n", "no polygons or triangle strips (it has 1 vertices or lines)"},
        {"nopoints.vtk", header + "POLYGONS 0 0\n", "has no POINTS section"},
        {"unknown.vtk", header + points + "BANANAS 3\n", ":7: unknown section 'BANANAS'"},
        {"truncated.vtk", binary.substr(0, binary.size() / 2), "more than the"},
        {"notxml.vtp", "<VTKFile type=\"PolyData\"><PolyData><Piece", "not well-formed XML"},
        {"grid.vtp", "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid/></VTKFile>", "is a VTK UnstructuredGrid file"},
        {"nopiece.vtp", "<VTKFile type=\"PolyData\"><PolyData/></VTKFile>", "has no PolyData piece"},
        {"lz4.vtp", "<VTKFile type=\"PolyData\" compressor=\"vtkLZ4DataCompressor\"><PolyData><Piece/></PolyData></VTKFile>",
         "is compressed by vtkLZ4DataCompressor"},
        {"count.vtp",
         "<VTKFile type=\"PolyData\"><PolyData><Piece NumberOfPoints=\"4\"><Points><DataArray type=\"Float32\" "
         "NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 0 1 0</DataArray></Points></Piece></PolyData></VTKFile>",
         ":1: NumberOfPoints is 4, its Points array holds 3"},
        {"base64.vtp",
         "<VTKFile type=\"PolyData\"><PolyData><Piece NumberOfPoints=\"1\"><Points><DataArray type=\"Float32\" "
         "NumberOfComponents=\"3\" format=\"binary\">@@@@</DataArray></Points></Piece></PolyData></VTKFile>",
         "is not base64"},
        {"onlypolys.vtp",
         "<VTKFile type=\"PolyData\"><PolyData><Piece NumberOfPoints=\"3\"><Points><DataArray type=\"Float32\" "
         "NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 0 1 0</DataArray></Points><Polys><DataArray type=\"Int32\" "
         "Name=\"connectivity\" format=\"ascii\">0 1 2</DataArray></Polys></Piece></PolyData></VTKFile>",
         "Polys needs both a connectivity and an offsets array"},
        {"zlibbroken.vtp", zlibBroken, "does not decompress"},
        {"appendedcut.vtp", raw.substr(0, raw.size() - 200) + "\n</AppendedData></VTKFile>", "truncated"},
        {"appendednoend.vtp", raw.substr(0, raw.find("<AppendedData") + 40), "AppendedData has no '_' or no end"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.name);
        writeText(dir / c.name, c.text);
        CHECK_THROWS_WITH_AS(readMesh(dir / c.name), doctest::Contains(c.message), IoError);
        CHECK_THROWS_WITH_AS(readMesh(dir / c.name), doctest::Contains(c.name), IoError);
    }
    // Every prefix of a binary legacy file and of a zlib .vtp is an error or a mesh, never a crash.
    for (const std::string* bytes : {&binary, &zlib, &raw}) {
        const std::string name = bytes == &binary ? "prefix.vtk" : "prefix.vtp";
        for (std::size_t n = 0; n < bytes->size(); n += 37) {
            writeText(dir / name, bytes->substr(0, n));
            try {
                (void)readMesh(dir / name);
            } catch (const IoError&) {
            }
        }
    }
}
