#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "runtime/io/mesh_io.h"
#include "runtime/model/mesh.h"
#include "runtime/base/text.h"
#include "tests/support/harness.h"

using namespace mgr;
using namespace mgr::test;

namespace fs = std::filesystem;

namespace {

const fs::path kFixtures = fs::path(MGR_SOURCE_DIR) / "nodes" / "shape" / "fixtures";

std::string sceneWithFile(const fs::path& file)
{
    return "mgr: 1\nnodes:\n  shape:\n    type: shape.mesh\n    file: " + file.string() + "\n";
}

std::shared_ptr<const Mesh> meshFromFile(const fs::path& file)
{
    return loadYaml(sceneWithFile(file))->evaluateAs<Mesh>("shape");
}

glm::vec3 faceNormal(const Mesh& m, const glm::uvec3& t)
{
    return glm::cross(m.positions[t.y] - m.positions[t.x], m.positions[t.z] - m.positions[t.x]);
}

// For a convex or star-shaped closed surface: every face and every vertex normal points away
// from the centre.
std::size_t inwardFaces(const Mesh& m, glm::vec3 centre)
{
    std::size_t n = 0;
    for (const auto& t : m.triangles)
        n += glm::dot(faceNormal(m, t), (m.positions[t.x] + m.positions[t.y] + m.positions[t.z]) / 3.0f - centre) <= 0;
    return n;
}

std::size_t inwardNormals(const Mesh& m, glm::vec3 centre)
{
    std::size_t n = 0;
    for (std::size_t i = 0; i < m.positions.size(); ++i) n += glm::dot(m.normals[i], m.positions[i] - centre) <= 0;
    return n;
}

double enclosedVolume(const Mesh& m)
{
    double v = 0;
    for (const auto& t : m.triangles)
        v += glm::dot(glm::dvec3(m.positions[t.x]), glm::cross(glm::dvec3(m.positions[t.y]), glm::dvec3(m.positions[t.z])));
    return v / 6;
}

// Triangles as a set, each rotated to start at its smallest index (a rotation keeps the winding).
std::set<std::array<std::uint32_t, 3>> triangleSet(const Mesh& m)
{
    std::set<std::array<std::uint32_t, 3>> out;
    for (const auto& t : m.triangles) {
        std::array<std::uint32_t, 3> a{t.x, t.y, t.z};
        std::rotate(a.begin(), std::min_element(a.begin(), a.end()), a.end());
        out.insert(a);
    }
    return out;
}

// A regular octahedron of radius 2 with (u, v, t) and medial positions: 6 vertices, 8 faces,
// counter-clockwise from outside.
Mesh octahedron()
{
    Mesh m;
    m.positions = {{2, 0, 0}, {-2, 0, 0}, {0, 2, 0}, {0, -2, 0}, {0, 0, 2}, {0, 0, -2}};
    m.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    for (const auto& p : m.positions) {
        m.uvt.push_back({p.x / 4 + 0.5f, p.y / 4 + 0.5f, 1.0f});
        m.medial.push_back(p * 0.25f);
    }
    m.computeNormals();
    return m;
}

void checkSameMesh(const Mesh& a, const Mesh& b)
{
    REQUIRE(a.positions.size() == b.positions.size());
    REQUIRE(a.normals.size() == b.normals.size());
    for (std::size_t i = 0; i < a.positions.size(); ++i) {
        CHECK(a.positions[i] == b.positions[i]);
        CHECK(glm::length(a.normals[i] - b.normals[i]) < 1e-6f);
    }
    CHECK(triangleSet(a) == triangleSet(b));
}

// A voxelized ball of `radius` mm around `centre` (world mm) as a label file, and its surface.
struct Ball {
    TempDir dir;
    std::shared_ptr<const Mesh> mesh;
    Ball(double radius, const Geometry& g, glm::dvec3 centre, int label = 3)
    {
        writeVolumeFile(dir / "seg.nrrd", g, ScalarType::U8, [&](int i, int j, int k) {
            return glm::length(g.indexToWorld({i, j, k}) - centre) <= radius ? label : 0;
        });
        writeText(dir / "s.yaml", "mgr: 1\nnodes:\n  seg: {type: image.labels, file: seg.nrrd}\n"
                                  "  ball: {type: shape.mesh, labels: seg, label: " + std::to_string(label) + "}\n");
        mesh = loadFile(dir / "s.yaml")->evaluateAs<Mesh>("ball");
    }
};

}  // namespace

TEST_CASE("nodes/shape.mesh: the seed's BYU cube (Example 1) parses to 8 vertices and 6 fanned quads")
{
    const auto cube = meshFromFile(kFixtures / "cube.byu");
    REQUIRE(cube->positions.size() == 8);
    CHECK(cube->triangles.size() == 12);
    CHECK(cube->area() == doctest::Approx(24.0));  // a 2 x 2 x 2 cube
    // Fused E12.5 fields: " 1.00000E+00 1.00000E+00-1.00000E+00" is (1, 1, -1).
    CHECK(cube->positions[1] == glm::vec3(1, 1, -1));
    CHECK(cube->positions[3] == glm::vec3(1, -1, -1));
    CHECK(cube->positions[6] == glm::vec3(-1, -1, 1));
    CHECK(isClosed(*cube));
    // The file winds three faces each way; the reader makes them all face out.
    CHECK(inwardFaces(*cube, glm::vec3(0)) == 0);
    CHECK(enclosedVolume(*cube) == doctest::Approx(8.0));
    REQUIRE(cube->normals.size() == 8);
    CHECK(inwardNormals(*cube, glm::vec3(0)) == 0);
    CHECK(cube->uvt.empty());
    CHECK(cube->medial.empty());
}

TEST_CASE("nodes/shape.mesh: BYU in Burkardt's layout: two vertices per line, polygons across lines, a pentagon")
{
    TempDir dir;
    // A pentagonal pyramid: the base is one 5-gon, its index list broken over two lines.
    std::ostringstream text;
    text << "1 6 6 20\n1 6\n";
    const double pi = std::acos(-1.0);
    std::vector<glm::dvec3> v;
    for (int k = 0; k < 5; ++k) v.push_back({std::cos(2 * pi * k / 5), std::sin(2 * pi * k / 5), 0});
    v.push_back({0, 0, 1});
    char field[32];
    for (std::size_t i = 0; i < v.size(); ++i) {
        for (int a = 0; a < 3; ++a) {
            std::snprintf(field, sizeof field, "%12.5E", v[i][a]);
            text << field;
        }
        if (i % 2 == 1) text << "\n";
    }
    text << "5 4 3\n2 -1 1 2 -6 2 3 -6 3 4 -6 4 5 -6 5 1 -6\n";
    text << "movie.byu data follows the geometry and is not read\n";
    writeText(dir / "pyramid.byu", text.str());
    const Mesh m = readMesh(dir / "pyramid.byu");
    CHECK(m.positions.size() == 6);
    CHECK(m.triangles.size() == 3 + 5);
    CHECK(isClosed(m));
    CHECK(m.positions[2].x == doctest::Approx(std::cos(4 * pi / 5)).epsilon(1e-5));
    CHECK(m.positions[5] == glm::vec3(0, 0, 1));
    CHECK(enclosedVolume(m) > 0);
}

TEST_CASE("nodes/shape.mesh: BYU sidecars give (u, v, t), medial positions and normals from the spokes")
{
    const auto cube = meshFromFile(kFixtures / "sidecars" / "cube.byu");
    REQUIRE(cube->positions.size() == 8);
    REQUIRE(cube->uvt.size() == 8);
    REQUIRE(cube->medial.size() == 8);
    CHECK(cube->uvt[1] == glm::vec3(1, 1, 1));
    CHECK(cube->uvt[6] == glm::vec3(0, 0, 1));
    CHECK(cube->medial[3] == glm::vec3(0.5f, -0.5f, 0));
    for (std::size_t i = 0; i < 8; ++i) {
        const glm::vec3 spoke = glm::normalize(cube->positions[i] - cube->medial[i]);
        CHECK(glm::length(cube->normals[i] - spoke) < 1e-6f);
    }
    CHECK(inwardNormals(*cube, glm::vec3(0)) == 0);
}

TEST_CASE("nodes/shape.mesh: a BYU normals sidecar wins over the spokes")
{
    TempDir dir;
    for (const char* name : {"cube.byu", "cube-mpos.byu"}) fs::copy_file(kFixtures / "sidecars" / name, dir / name);
    std::string normals = "1 8 1 3\n1 1\n";
    for (int i = 0; i < 8; ++i) normals += "0 0 2\n";
    writeText(dir / "cube-normals.byu", normals + "1 2 -3\n");
    const Mesh m = readMesh(dir / "cube.byu");
    REQUIRE(m.normals.size() == 8);
    for (const auto& n : m.normals) CHECK(n == glm::vec3(0, 0, 1));  // normalized
    CHECK(m.medial.size() == 8);
}

TEST_CASE("nodes/shape.mesh: a sidecar with another vertex count is an error naming both files")
{
    TempDir dir;
    fs::copy_file(kFixtures / "cube.byu", dir / "cube.byu");
    writeText(dir / "cube-uvt.byu", "1 7 1 3\n1 1\n0 0 1\n0 0 1\n0 0 1\n0 0 1\n0 0 1\n0 0 1\n0 0 1\n1 2 -3\n");
    const SceneError e = expectSceneError(sceneWithFile(dir / "cube.byu"));
    CHECK(e.nodeId() == "shape");
    CHECK(e.field() == "file");
    CHECK(e.line() == 5);
    CHECK(e.message().find("cube-uvt.byu': 7 vertices, but 'cube.byu' has 8") != std::string::npos);
}

TEST_CASE("nodes/shape.mesh: corrupt BYU files give the file and line")
{
    TempDir dir;
    const std::string cube = [] {
        std::ifstream in(kFixtures / "cube.byu");
        std::ostringstream s;
        s << in.rdbuf();
        return s.str();
    }();
    const auto errorOf = [&](const std::string& text) {
        writeText(dir / "bad.byu", text);
        try {
            readMesh(dir / "bad.byu");
        } catch (const IoError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    const std::string where = "'" + (dir / "bad.byu").string() + "':";
    SUBCASE("an index out of range")
    {
        std::string text = cube;
        text.replace(text.find("1 3 4 -2"), 8, "1 3 9 -2");
        CHECK(errorOf(text) == where + "11: polygon 1: vertex index 9 is outside 1..8 (1-based)");
    }
    SUBCASE("a word among the numbers")
    {
        std::string text = cube;
        text.replace(text.find("-1.00000E+00-1.00000E+00-1.00000E+00"), 12, "-1.00000E+0x");
        CHECK(errorOf(text) == where + "10: expected a number in vertex 8 of 8, got '-1.00000E+0x-1.00000E+00'");
    }
    SUBCASE("truncated in the vertex list")
    {
        CHECK(errorOf(cube.substr(0, cube.find("-1.00000E+00 1.00000E+00 1.00000E+00"))) ==
              where + "6: the file ends in vertex 5 of 8 (truncated?)");
    }
    SUBCASE("truncated in the polygon list")
    {
        CHECK(errorOf(cube.substr(0, cube.find("3 7 8 -4"))) == where + "12: the file ends in polygon 6 of 6 (truncated?)");
    }
    SUBCASE("a header claiming a billion vertices allocates nothing")
    {
        CHECK(errorOf("1 1000000000 1 3\n1 1\n0 0 0\n") ==
              where + "1: the header declares 1000000000 vertices in 1 part(s), more than the remaining 10 bytes can hold "
                      "(truncated or corrupt)");
    }
    SUBCASE("a polygon of two vertices")
    {
        CHECK(errorOf("1 3 1 2\n1 1\n0 0 0 1 0 0 0 1 0\n1 -2\n") == where + "4: polygon 1 has 2 vertices; at least 3 are needed");
    }
    SUBCASE("a float where an index belongs")
    {
        CHECK(errorOf("1 3 1 3\n1 1\n0 0 0 1 0 0 0 1 0\n1 2.0 -3\n") ==
              where + "4: expected an integer in polygon 1 of 1, got '2.0'");
    }
    SUBCASE("the edge count disagrees with the polygons")
    {
        CHECK(errorOf("1 3 1 4\n1 1\n0 0 0 1 0 0 0 1 0\n1 2 -3\n").find("declares 4 polygon indices") != std::string::npos);
    }
    SUBCASE("a part range outside the polygons")
    {
        CHECK(errorOf("1 3 1 3\n1 2\n0 0 0 1 0 0 0 1 0\n1 2 -3\n") == where + "2: part 1 covers polygons 1..2, outside 1..1");
    }
    SUBCASE("an empty file")
    {
        CHECK(errorOf("") == where + "1: the file ends in the header (truncated?)");
    }
}

TEST_CASE("nodes/shape.mesh: PLY round trip, binary and ASCII")
{
    TempDir dir;
    const Mesh original = octahedron();
    for (const auto encoding : {MeshEncoding::Binary, MeshEncoding::Ascii}) {
        const fs::path file = dir / (encoding == MeshEncoding::Binary ? "binary.ply" : "ascii.ply");
        writeMesh(original, file, encoding);
        const Mesh back = readMesh(file);
        checkSameMesh(original, back);
        CHECK(back.uvt.empty());  // PLY keeps positions and normals only
    }
    std::ifstream ascii(dir / "ascii.ply");
    std::string first;
    std::getline(ascii, first);
    CHECK(first == "ply");
    CHECK(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator{}) == 2);  // no temporaries left
}

TEST_CASE("nodes/shape.mesh: OBJ, STL and OFF through the node")
{
    TempDir dir;
    // A unit right tetrahedron, counter-clockwise from outside.
    const std::string points = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
    writeText(dir / "tet.obj", "# tetrahedron\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                               "vn -1 -1 -1\nvn 1 0 0\nvn 0 1 0\nvn 0 0 1\n"
                               "f 1//1 3//3 2//2\nf 1//1 2//2 4//4\nf 1//1 4//4 3//3\nf 2//2 3//3 4//4\n");
    writeText(dir / "tet.off", "OFF\n4 4 6\n" + points + "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
    std::string stl = "solid tet\n";
    const char* facets[] = {"0 0 0|0 1 0|1 0 0", "0 0 0|1 0 0|0 0 1", "0 0 0|0 0 1|0 1 0", "1 0 0|0 1 0|0 0 1"};
    for (const char* f : facets) {
        stl += "facet normal 0 0 0\nouter loop\n";
        for (const auto& v : split(f, '|')) stl += "vertex " + v + "\n";
        stl += "endloop\nendfacet\n";
    }
    writeText(dir / "tet.stl", stl + "endsolid tet\n");
    const double area = 1.5 + std::sqrt(3.0) / 2;
    for (const char* name : {"tet.obj", "tet.off", "tet.stl"}) {
        CAPTURE(name);
        const auto m = meshFromFile(dir / name);
        CHECK(m->positions.size() == 4);
        CHECK(m->triangles.size() == 4);
        CHECK(m->area() == doctest::Approx(area));
        CHECK(enclosedVolume(*m) == doctest::Approx(1.0 / 6));
        CHECK(inwardNormals(*m, glm::vec3(0.25f)) == 0);
    }
    // OBJ's own normals are kept (normalized); the others are computed.
    const auto obj = meshFromFile(dir / "tet.obj");
    CHECK(glm::length(obj->normals[0] - glm::normalize(glm::vec3(-1))) < 1e-6f);
    CHECK(obj->normals[1] == glm::vec3(1, 0, 0));
}

TEST_CASE("nodes/shape.mesh: glTF round trip (.gltf and .glb) keeps normals, _UVT and _MEDIAL")
{
    TempDir dir;
    const Mesh original = octahedron();
    for (const char* name : {"octahedron.gltf", "octahedron.glb"}) {
        CAPTURE(name);
        writeMesh(original, dir / name);
        const Mesh back = readMesh(dir / name);
        checkSameMesh(original, back);
        REQUIRE(back.uvt.size() == 6);
        REQUIRE(back.medial.size() == 6);
        for (std::size_t i = 0; i < 6; ++i) {
            CHECK(back.uvt[i] == original.uvt[i]);
            CHECK(back.medial[i] == original.medial[i]);
        }
    }
    std::ifstream json(dir / "octahedron.gltf");
    std::ostringstream text;
    text << json.rdbuf();
    CHECK(text.str().find("\"_UVT\"") != std::string::npos);
    CHECK(text.str().find("data:application/octet-stream;base64,") != std::string::npos);  // one self-contained file
    std::ifstream glb(dir / "octahedron.glb", std::ios::binary);
    char magic[4] = {};
    glb.read(magic, 4);
    CHECK(std::string(magic, 4) == "glTF");
}

TEST_CASE("nodes/shape.mesh: glTF is written in metres with +Y up: the node maps superior to +Y, anterior to +Z, left to +X")
{
    TempDir dir;
    writeMesh(octahedron(), dir / "o.gltf");
    std::ifstream in(dir / "o.gltf");
    const Json gltf = Json::parse(in);
    const Json& matrix = gltf["nodes"][0]["matrix"];
    REQUIRE(matrix.size() == 16);
    glm::dmat4 m;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) m[c][r] = matrix[static_cast<std::size_t>(c * 4 + r)].get<double>();
    const auto toGltf = [&](glm::dvec3 lps) { return glm::dvec3(m * glm::dvec4(lps, 1.0)); };
    CHECK(glm::length(toGltf({0, 0, 1000}) - glm::dvec3(0, 1, 0)) < 1e-12);   // 1 m superior: up
    CHECK(glm::length(toGltf({0, -1000, 0}) - glm::dvec3(0, 0, 1)) < 1e-12);  // 1 m anterior: the front
    CHECK(glm::length(toGltf({1000, 0, 0}) - glm::dvec3(1, 0, 0)) < 1e-12);   // 1 m left: +X
    CHECK(glm::determinant(glm::dmat3(m)) > 0);  // a rotation and a scale: the winding stays
}

TEST_CASE("nodes/shape.mesh: glTF node transforms, 16-bit indices and a mesh without normals")
{
    TempDir dir;
    // One triangle (3 float positions, then 3 uint16 indices and 2 bytes of padding), placed by a
    // node that scales by 2 and then moves by (10, 0, 0).
    std::vector<unsigned char> bytes;
    const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const std::uint16_t indices[4] = {0, 1, 2, 0};
    bytes.insert(bytes.end(), reinterpret_cast<const unsigned char*>(positions), reinterpret_cast<const unsigned char*>(positions) + 36);
    bytes.insert(bytes.end(), reinterpret_cast<const unsigned char*>(indices), reinterpret_cast<const unsigned char*>(indices) + 8);
    fs::path bin = dir / "tri.bin";
    {
        std::ofstream out(bin, std::ios::binary);
        out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    }
    writeText(dir / "tri.gltf", R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
 "nodes": [{"translation": [10, 0, 0], "children": [1]}, {"scale": [2, 2, 2], "mesh": 0}],
 "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
 "buffers": [{"uri": "tri.bin", "byteLength": 44}],
 "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
               {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}]})");
    const Mesh m = readMesh(dir / "tri.gltf");
    REQUIRE(m.positions.size() == 3);
    // glTF's metres, +Y up, front +Z, in LPS millimetres: (X, Y, Z) m -> (1000 X, -1000 Z, 1000 Y) mm.
    CHECK(glm::length(m.positions[1] - glm::vec3(12000, 0, 0)) < 1e-3f);
    CHECK(glm::length(m.positions[2] - glm::vec3(10000, 0, 2000)) < 1e-3f);
    CHECK(m.area() == doctest::Approx(2.0e6));
    CHECK(glm::length(m.normals[0] - glm::vec3(0, -1, 0)) < 1e-6f);  // computed (none in the file): glTF's +Z is anterior

    // An accessor that claims more than its buffer view holds is refused, not read past.
    std::string text;
    {
        std::ifstream in(dir / "tri.gltf");
        std::ostringstream s;
        s << in.rdbuf();
        text = s.str();
    }
    text.replace(text.find("\"count\": 3, \"type\": \"VEC3\""), 10, "\"count\": 9");
    writeText(dir / "long.gltf", text);
    CHECK_THROWS_WITH_AS(readMesh(dir / "long.gltf"), doctest::Contains("reaches past the end of its buffer"), IoError);
}

TEST_CASE("nodes/shape.mesh: garbage and truncated files are errors, not crashes")
{
    TempDir dir;
    std::string noise;
    for (int i = 0; i < 2000; ++i) noise += static_cast<char>((i * 7919 + 13) % 251);
    const std::vector<std::pair<std::string, std::string>> files = {
        {"noise.obj", noise},
        {"noise.ply", "ply\n" + noise},
        {"noise.off", noise},
        {"noise.stl", noise.substr(0, 84)},
        {"noise.gltf", noise},
        {"noise.glb", "glTF" + noise},
        {"noise.byu", noise},
        {"huge.ply", "ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\nproperty float y\n"
                     "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n"},
        {"huge.off", "OFF\n300000000 1 0\n0 0 0\n"},
        {"badindex.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                         "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"},
        {"truncated.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                          "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\nabc"},
        {"badindex.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n"},
        {"word.off", "OFF\n3 1 0\n0 0 0\n1 0 x\n"},
        {"badindex.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99\n"},
        {"empty.obj", ""},
        // Found by fuzzing: OpenMesh's PLY reader crashes on these headers; MGR checks them first.
        {"misspelt.ply", "ply\nformat ascii 1.0\nelemt vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                         "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"},
        {"orphan.ply", "ply\nformat ascii 1.0\nproperty float x\nelement vertex 1\nend_header\n0\n"},
        {"noformat.ply", "ply\nelement vertex 1\nproperty float x\nend_header\n0\n"},
        {"keyword.off", "OFFp\n"},  // found by fuzzing: OpenMesh allocated without bound
        {"nocounts.off", "OFF\n# only a comment\n"},
        {"samelinecounts.off", "OFF 4 0\n"},  // found by fuzzing: OpenMesh reserved without bound
        {"shortface.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n 2\n"},  // OpenMesh ran out of memory
        {"binary.off", "OFF BINARY\n"},
        {"fourd.off", "4OFF\n1 0 0\n0 0 0 0\n"},
        // Found by fuzzing: OpenMesh looped for ever on these PLY headers, asserted on the OBJ face.
        {"version.ply", "ply\nformat ascii x.0\nelement vertex 1\nproperty float x\nend_header\n0\n"},
        {"type.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty floproperty x\nend_header\n0\n"},
        {"shortlist.ply", "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar indices\nend_header\n0\n"},
        {"noindex.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf /1 2 3\n"},
        // Found by fuzzing in CI: OpenMesh pushed vertex handles without bound on a word that is no number.
        {"words.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1\n 1.0E+00-1.0E+00\n3 0 1 2\n"},
        {"twovertex.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n"},
        // Found by fuzzing: OpenMesh's header reader looped for ever on a vertical tab.
        {"vtab.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\velement face ices\n"
                     "end_header\n0 0 0\n1 0 0\n0 1 0\n1 0 1 2\n"},
    };
    for (const auto& [name, text] : files) {
        const std::string file = name;  // CAPTURE is a lambda: clang 14 cannot capture a structured binding
        CAPTURE(file);
        writeText(dir / name, text);
        CHECK_THROWS_AS(readMesh(dir / name), IoError);
    }
    CHECK_THROWS_WITH_AS(readMesh(dir / "badindex.obj"), doctest::Contains("refers to a vertex that does not exist"), IoError);
    CHECK_THROWS_WITH_AS(readMesh(dir / "huge.ply"), doctest::Contains("more than a"), IoError);
    CHECK_THROWS_WITH_AS(readMesh(dir / "badindex.off"), doctest::Contains("refers to a vertex that does not exist"), IoError);
    CHECK_THROWS_WITH_AS(readMesh(dir / "truncated.ply"), doctest::Contains("not a readable ply file"), IoError);
    CHECK_THROWS_WITH_AS(readMesh(dir / "misspelt.ply"), doctest::Contains("misspelt.ply':3: unknown header line 'elemt vertex 3'"), IoError);
    CHECK_THROWS_WITH_AS(readMesh(dir / "orphan.ply"), doctest::Contains(":3: a property before any element"), IoError);
    CHECK_THROWS_WITH_AS(readMesh(dir / "vtab.ply"), doctest::Contains("vtab.ply':6: a control character (byte 0x0B) in the header"), IoError);
    CHECK_THROWS_WITH_AS(readMesh(dir / "noformat.ply"), doctest::Contains("needs a 'format' line"), IoError);
    CHECK_THROWS_WITH_AS(readMesh(dir / "keyword.off"), doctest::Contains(":1: expected the OFF keyword"), IoError);
    CHECK_THROWS_WITH_AS(readMesh(dir / "samelinecounts.off"), doctest::Contains(":1: the counts 'VERTICES FACES EDGES' go on their own line"), IoError);
    CHECK_THROWS_WITH_AS(readMesh(dir / "shortface.off"), doctest::Contains(":7: expected a face 'N i1 ... iN'"), IoError);
    CHECK_THROWS_WITH_AS(readMesh(dir / "binary.off"), doctest::Contains("binary OFF is not read"), IoError);
    CHECK_THROWS_WITH_AS(readMesh(dir / "version.ply"), doctest::Contains(":2: expected one 'format"), IoError);
    CHECK_THROWS_WITH_AS(readMesh(dir / "words.ply"), doctest::Contains(":13: '1.0E+00-1.0E+00' is not a number"), IoError);
    CHECK_THROWS_WITH_AS(readMesh(dir / "type.ply"), doctest::Contains(":4: expected 'property TYPE NAME'"), IoError);
    CHECK_THROWS_WITH_AS(readMesh(dir / "noindex.obj"), doctest::Contains(":4: a face vertex must be V, V/T, V//N or V/T/N"), IoError);
    CHECK_THROWS_WITH_AS(readMesh(dir / "twovertex.obj"), doctest::Contains(":3: a face needs three or more vertices"), IoError);
    CHECK_THROWS_WITH_AS(readMesh(dir / "nocounts.off"), doctest::Contains("ends before the 'VERTICES FACES EDGES' line"), IoError);
}

TEST_CASE("nodes/shape.mesh: STL (binary and ASCII) and OBJ are written as well as read")
{
    TempDir dir;
    const Mesh original = octahedron();
    for (const auto& file : std::vector<std::pair<std::string, MeshEncoding>>{
             {"binary.stl", MeshEncoding::Binary}, {"ascii.stl", MeshEncoding::Ascii}, {"mesh.obj", MeshEncoding::Binary}}) {
        const std::string& name = file.first;
        const MeshEncoding encoding = file.second;
        CAPTURE(name);
        writeMesh(original, dir / name, encoding);
        const Mesh back = readMesh(dir / name);
        REQUIRE(back.triangles.size() == original.triangles.size());
        // STL repeats each corner per face; positions agree whatever the indexing.
        for (size_t t = 0; t < back.triangles.size(); ++t)
            for (int k = 0; k < 3; ++k) {
                const glm::vec3 a = back.positions[back.triangles[t][k]];
                bool found = false;
                for (const auto& p : original.positions) found = found || glm::length(a - p) < 1e-6f;
                CHECK(found);
            }
        CHECK(std::abs(back.area() - original.area()) < 1e-4 * original.area());
    }
    std::ifstream ascii(dir / "ascii.stl");
    std::string first;
    std::getline(ascii, first);
    CHECK(first.rfind("solid", 0) == 0);
    std::ifstream obj(dir / "mesh.obj");
    std::string text((std::istreambuf_iterator<char>(obj)), {});
    CHECK(text.find("\nf ") != std::string::npos);
}

namespace {
// A mesh whose every vertex lies in the octant x, y, z > 0, to see a flip of x and y.
Mesh offsetOctahedron()
{
    Mesh m = octahedron();
    for (auto& p : m.positions) p += glm::vec3(10, 20, 30);
    return m;
}

std::string readBytes(const fs::path& file)
{
    std::ifstream in(file, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), {});
}
}  // namespace

TEST_CASE("nodes/shape.mesh: 3D Slicer's SPACE=RAS tag in STL, PLY and OBJ headers flips x and y, MGR's STL says LPS")
{
    TempDir dir;
    const Mesh original = offsetOctahedron();
    writeMesh(original, dir / "lps.stl");
    const std::string binary = readBytes(dir / "lps.stl");
    CHECK(binary.rfind("SPACE=LPS", 0) == 0);
    const Mesh lps = readMesh(dir / "lps.stl");
    CHECK(lps.boundsMin().x > 0);

    // The same facets, tagged RAS as Slicer writes them.
    std::string ras = binary;
    const std::string tag = "SPACE=RAS";
    std::copy(tag.begin(), tag.end(), ras.begin());
    writeText(dir / "ras.stl", ras);
    writeMesh(original, dir / "plain.ply", MeshEncoding::Ascii);
    std::string ply = readBytes(dir / "plain.ply");
    ply.insert(ply.find('\n', ply.find("format")) + 1, "comment SPACE=RAS\n");
    writeText(dir / "ras.ply", ply);
    writeMesh(original, dir / "plain.obj");
    writeText(dir / "ras.obj", "# SPACE=RAS\n" + readBytes(dir / "plain.obj"));
    writeMesh(original, dir / "ascii.stl", MeshEncoding::Ascii);
    std::string ascii = readBytes(dir / "ascii.stl");
    ascii.insert(ascii.find('\n'), " SPACE=RAS");
    writeText(dir / "ras-ascii.stl", ascii);
    for (const char* name : {"ras.stl", "ras.ply", "ras.obj", "ras-ascii.stl"}) {
        CAPTURE(name);
        const Mesh m = readMesh(dir / name);
        CHECK(m.boundsMin().x == doctest::Approx(-12).epsilon(1e-5));
        CHECK(m.boundsMax().y == doctest::Approx(-18).epsilon(1e-5));
        CHECK(m.boundsMin().z == doctest::Approx(28).epsilon(1e-5));
        CHECK(m.volume() > 0);  // still wound outward
    }
    CHECK(readMesh(dir / "plain.ply").boundsMin().x == doctest::Approx(8).epsilon(1e-5));
}

TEST_CASE("nodes/shape.mesh: writeMesh refuses unknown formats and leaves nothing behind on failure")
{
    TempDir dir;
    CHECK_THROWS_WITH_AS(writeMesh(octahedron(), dir / "x.off"), doctest::Contains("supported: .ply, .stl, .obj, .gltf, .glb"), IoError);
    CHECK_THROWS_AS(writeMesh(octahedron(), dir / "missing" / "x.ply"), IoError);
    CHECK_THROWS_AS(writeMesh(octahedron(), dir / "missing" / "x.glb"), IoError);
    CHECK(fs::is_empty(dir.path()));
    // A mesh without normals gets computed ones.
    Mesh bare = octahedron();
    bare.normals.clear();
    writeMesh(bare, dir / "bare.ply");
    CHECK(readMesh(dir / "bare.ply").normals.size() == 6);
}

TEST_CASE("nodes/shape.mesh: marching cubes of a voxelized sphere (r = 10 mm, 1 mm voxels)")
{
    Geometry g;
    g.size = {28, 28, 28};
    g.origin = {-13.5, -13.5, -13.5};  // voxel centres at half-millimetres: the ball is not grid-aligned
    const double r = 10;
    Ball ball(r, g, glm::dvec3(0.2, -0.3, 0.1));
    const Mesh& m = *ball.mesh;
    REQUIRE(m.triangles.size() > 1000);
    CHECK(isClosed(m));
    const glm::vec3 centre(0.2f, -0.3f, 0.1f);
    double worst = 0;
    for (const auto& p : m.positions) worst = std::max(worst, std::abs(glm::length(glm::dvec3(p - centre)) - r));
    CHECK(worst <= 1.0);  // within one voxel of the sphere
    const double sphereArea = 4 * std::acos(-1.0) * r * r;
    // Marching cubes on a binary mask puts vertices on voxel-edge midpoints: the staircase's
    // facets overestimate the area by a bias that does not shrink with resolution (measured
    // +7.4 % to +12.4 % for r = 5, +8.2 % to +9.2 % for r = 10 and 20, over four sub-voxel
    // centres; docs/meshes.md). The band brackets the bias; the volume is nearly unbiased.
    CHECK(m.area() / sphereArea > 1.05);
    CHECK(m.area() / sphereArea < 1.12);
    CHECK(enclosedVolume(m) == doctest::Approx(sphereArea * r / 3).epsilon(0.02));
    CHECK(inwardFaces(m, centre) == 0);
    CHECK(inwardNormals(m, centre) == 0);
}

TEST_CASE("nodes/shape.mesh: marching cubes follows the grid's spacing, origin and direction, a label at the edge is closed")
{
    Geometry g;
    g.size = {24, 24, 14};
    g.spacing = {0.5, 0.5, 1.0};
    g.origin = {100, -50, 20};
    g.direction = glm::dmat3(-1, 0, 0, 0, 1, 0, 0, 0, 1);  // x runs towards -x in the world: a mirror
    // A ball of radius 6 mm centred in the grid, and cut by its last slices.
    const glm::dvec3 centre = g.indexToWorld({11.5, 11.5, 9});
    Ball ball(6, g, centre, 7);
    const Mesh& m = *ball.mesh;
    CHECK(isClosed(m));
    const glm::vec3 mid = (m.boundsMin() + m.boundsMax()) * 0.5f;
    CHECK(std::abs(mid.x - centre.x) < 1e-3);  // the ball is symmetric about its centre in x and y
    CHECK(std::abs(mid.y - centre.y) < 1e-3);
    CHECK(m.boundsMax().z == doctest::Approx(g.indexToWorld({0, 0, 13.5}).z));  // half a voxel past the last slice
    CHECK(enclosedVolume(m) > 0);  // outward despite the mirror
}

TEST_CASE("nodes/shape.mesh: scene errors at the right line")
{
    TempDir dir;
    SUBCASE("an unknown extension")
    {
        writeText(dir / "shape.xyz", "x");
        const SceneError e = expectSceneError(sceneWithFile(dir / "shape.xyz"));
        CHECK(e.line() == 5);
        CHECK(e.field() == "file");
        CHECK(e.message() == "unsupported mesh format '.xyz' (supported: .obj, .ply, .stl, .off, .gltf, .glb, .byu, .vtk, .vtp)");
    }
    SUBCASE("a missing file")
    {
        const SceneError e = expectSceneError(sceneWithFile(dir / "nothing.byu"));
        CHECK(e.line() == 5);
        CHECK(e.message().find("cannot find") != std::string::npos);
    }
    SUBCASE("a corrupt file")
    {
        writeText(dir / "bad.byu", "1 3 1 3\n1 1\n0 0 0 1 0 0 0 1 0\n1 2 -4\n");
        const SceneError e = expectSceneError(sceneWithFile(dir / "bad.byu"));
        CHECK(e.line() == 5);
        CHECK(e.nodeId() == "shape");
        CHECK(e.message().find("bad.byu':4: polygon 1: vertex index -4 is outside 1..3") != std::string::npos);
    }
    SUBCASE("both a file and labels")
    {
        const SceneError e = expectSceneError("mgr: 1\nnodes:\n  seg: {type: image.labels, file: seg.nrrd}\n"
                                              "  shape:\n    type: shape.mesh\n    file: a.ply\n    labels: seg\n");
        CHECK(e.nodeId() == "shape");
        CHECK(e.line() == 4);
    }
    SUBCASE("a label value with a file")
    {
        fs::copy_file(kFixtures / "cube.byu", dir / "cube.byu");
        const SceneError e = expectSceneError(sceneWithFile(dir / "cube.byu") + "    label: 2\n");
        CHECK(e.line() == 6);
        CHECK(e.field() == "label");
    }
    SUBCASE("a label the volume does not have")
    {
        Geometry g;
        g.size = {8, 8, 8};
        writeVolumeFile(dir / "seg.nrrd", g, ScalarType::U8, [](int i, int, int) { return i < 4 ? 2 : 0; });
        const SceneError e = expectSceneError("mgr: 1\nnodes:\n  seg: {type: image.labels, file: " + (dir / "seg.nrrd").string() +
                                              "}\n  shape:\n    type: shape.mesh\n    labels: seg\n    label: 5\n");
        CHECK(e.line() == 7);
        CHECK(e.field() == "label");
        CHECK(e.message() == "no voxel of 'seg' has the value 5 (present: 2)");
    }
}

TEST_CASE("nodes/shape.mesh: a transform moves the vertices about the box centre or a given center, and turns the normals")
{
    TempDir dir;
    writeText(dir / "tet.off", "OFF\n4 4 6\n0 0 0\n2 0 0\n0 2 0\n0 0 2\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
    writeText(dir / "s.yaml", "mgr: 1\nnodes:\n"
                              "  still: {type: shape.mesh, file: tet.off}\n"
                              "  own: {type: shape.mesh, file: tet.off, transform: {rotate: [0, 0, 90]}}\n"
                              "  given: {type: shape.mesh, file: tet.off, transform: {rotate: [0, 0, 90], translate: [0, 0, 5], center: [10, 0, 0]}}\n");
    auto f = loadFile(dir / "s.yaml");
    auto still = f->evaluateAs<Mesh>("still"), own = f->evaluateAs<Mesh>("own"), given = f->evaluateAs<Mesh>("given");
    // About the box centre (1, 1, 1): (2, 0, 0) turns to (2, 2, 0).
    CHECK(glm::length(own->positions[1] - glm::vec3(2, 2, 0)) < 1e-5f);
    CHECK(glm::length((own->boundsMin() + own->boundsMax()) * 0.5f - glm::vec3(1, 1, 1)) < 1e-5f);
    // About (10, 0, 0), then up 5: the origin goes to (10, -10, 5).
    CHECK(glm::length(given->positions[0] - glm::vec3(10, -10, 5)) < 1e-4f);
    for (std::size_t i = 0; i < still->normals.size(); ++i) {
        const glm::vec3 n = still->normals[i];
        CHECK(glm::length(given->normals[i] - glm::vec3(-n.y, n.x, n.z)) < 1e-5f);
    }
    CHECK(enclosedVolume(*given) == doctest::Approx(enclosedVolume(*still)));
}

namespace {
// The octahedron without the faces around vertex `apex`: one hole, a square rim.
Mesh openOctahedron(std::uint32_t apex)
{
    Mesh m = octahedron();
    std::vector<glm::uvec3> kept;
    for (const auto& t : m.triangles)
        if (t.x != apex && t.y != apex && t.z != apex) kept.push_back(t);
    m.triangles = kept;
    return m;
}
}  // namespace

TEST_CASE("nodes/shape.mesh: closeHoles lids each hole, wound with its rim, with the rim's mean attributes")
{
    Mesh m = openOctahedron(4);  // the top four faces gone
    REQUIRE_FALSE(isClosed(m));
    CHECK(closeHoles(m) == 1);
    CHECK(isClosed(m));
    REQUIRE(m.positions.size() == 7);
    CHECK(glm::length(m.positions[6]) < 1e-6f);       // the square rim's centroid
    CHECK(m.normals[6].z == doctest::Approx(1.0f));   // the lid faces up, away from the rest
    CHECK(glm::length(m.uvt[6] - glm::vec3(0.5f, 0.5f, 1.0f)) < 1e-6f);
    CHECK(glm::length(m.medial[6]) < 1e-6f);
    CHECK(orientTriangles(m) == 0);    // the lid agrees with its rim, and the solid faces out
    CHECK(enclosedVolume(m) > 0);

    // A closed mesh is left alone; a fin on one edge (three triangles) cannot be closed.
    Mesh closed = octahedron();
    CHECK(closeHoles(closed) == 0);
    CHECK(closed.triangles.size() == 8);
    Mesh fin = octahedron();
    fin.positions.push_back({3, 3, 0});
    fin.normals.push_back({0, 0, 1});
    fin.uvt.push_back({0, 0, 0});
    fin.medial.push_back({0, 0, 0});
    fin.triangles.push_back({0, 2, 6});  // on edge (0, 2), which two faces share already
    closeHoles(fin);
    CHECK_FALSE(isClosed(fin));
}

TEST_CASE("nodes/shape.mesh: close_holes closes a file's open surface, an unclosable one is an error at its line")
{
    TempDir dir;
    // A tube: a cylinder of 16 sides without its ends, two holes.
    Mesh tube;
    const int sides = 16;
    for (int k = 0; k < sides; ++k) {
        const float a = 2.0f * 3.14159265f * static_cast<float>(k) / sides;
        tube.positions.push_back({5.0f * std::cos(a), 5.0f * std::sin(a), -10.0f});
        tube.positions.push_back({5.0f * std::cos(a), 5.0f * std::sin(a), 10.0f});
    }
    for (std::uint32_t k = 0; k < sides; ++k) {
        const std::uint32_t a = 2 * k, b = 2 * ((k + 1) % sides);
        tube.triangles.push_back({a, b, b + 1});
        tube.triangles.push_back({a, b + 1, a + 1});
    }
    tube.computeNormals();
    writeMesh(tube, dir / "tube.ply");
    writeText(dir / "s.yaml", "mgr: 1\nnodes:\n  open: {type: shape.mesh, file: tube.ply}\n"
                              "  shut: {type: shape.mesh, file: tube.ply, close_holes: true}\n");
    auto f = loadFile(dir / "s.yaml");
    CHECK_FALSE(isClosed(*f->evaluateAs<Mesh>("open")));
    const auto shut = f->evaluateAs<Mesh>("shut");
    CHECK(isClosed(*shut));
    CHECK(shut->triangles.size() == tube.triangles.size() + 2 * sides);
    CHECK(enclosedVolume(*shut) == doctest::Approx(20.0 * 0.5 * sides * 25.0 * std::sin(2.0 * 3.14159265 / sides)).epsilon(1e-3));

    // The seed's cube without its face 3 7 8 4 (open), with a fin on edge 1-2, which two faces
    // share already: three triangles on one edge. (BYU is read by MGR itself, which keeps the
    // fin; OpenMesh's readers drop such faces.)
    writeText(dir / "fin.byu", "1 9 6 23 0\n1 6\n"
                               "1 1 1\n1 1 -1\n1 -1 1\n1 -1 -1\n-1 1 1\n-1 1 -1\n-1 -1 1\n-1 -1 -1\n3 3 0\n"
                               "1 3 4 -2 5 7 8 -6 1 5 6 -2\n1 5 7 -3 2 6 8 -4\n1 2 -9\n");
    writeText(dir / "bad.yaml", "mgr: 1\nnodes:\n  shut:\n    type: shape.mesh\n    file: fin.byu\n    close_holes: true\n");
    const SceneError e = expectSceneErrorInFile(dir / "bad.yaml");
    CHECK(e.nodeId() == "shut");
    CHECK(e.line() == 6);
    CHECK(e.message().find("cannot be closed") != std::string::npos);
}
