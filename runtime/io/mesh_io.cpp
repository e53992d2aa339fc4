#include "runtime/io/mesh_io.h"

// OpenMesh's IO header must come before its mesh kernels (it registers the readers).
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <tiny_gltf.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <numeric>
#include <sstream>

#include "runtime/engine/scene_error.h"
#include "runtime/base/paths.h"
#include "runtime/base/text.h"

namespace mgr {

namespace fs = std::filesystem;

namespace {

std::string quoted(const fs::path& path) { return "'" + path.string() + "'"; }

// An inconsistent Mesh is MGR's bug, not the input's: RuntimeError.
void checkConsistent(const Mesh& m, const fs::path& path)
{
    const std::size_t n = m.positions.size();
    const auto fits = [n](std::size_t size) { return size == 0 || size == n; };
    if (!fits(m.normals.size()) || !fits(m.uvt.size()) || !fits(m.medial.size()))
        throw RuntimeError(quoted(path) + ": cannot write a mesh whose attributes and positions differ in count");
    for (const auto& t : m.triangles)
        if (t.x >= n || t.y >= n || t.z >= n)
            throw RuntimeError(quoted(path) + ": cannot write a mesh with a vertex index out of range");
}

// Per-vertex normals from the file where they are usable, face averages where a vertex has
// none (zero length: OpenMesh's duplicated non-manifold vertices, zero spokes).
void fillMissingNormals(Mesh& m)
{
    if (m.normals.size() != m.positions.size()) return m.computeNormals();
    std::vector<std::size_t> missing;
    for (std::size_t i = 0; i < m.normals.size(); ++i) {
        const float l = glm::length(m.normals[i]);
        if (!(l > 1e-12f) || !std::isfinite(l)) missing.push_back(i);
        else m.normals[i] /= l;
    }
    if (missing.empty()) return;
    Mesh faces;
    faces.positions = m.positions;
    faces.triangles = m.triangles;
    faces.computeNormals();
    for (std::size_t i : missing) m.normals[i] = faces.normals[i];
}

// Polygon (0-based vertex indices) into a fan of triangles; degenerate fan triangles (a
// repeated index, as some writers pad triangles into quads) are left out.
void addFan(const std::vector<std::uint32_t>& polygon, std::vector<glm::uvec3>& triangles)
{
    for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {
        const glm::uvec3 t{polygon[0], polygon[k], polygon[k + 1]};
        if (t.x != t.y && t.y != t.z && t.x != t.z) triangles.push_back(t);
    }
}

// ---------------------------------------------------------------------------------------------
// BYU (Burkardt's description, https://people.sc.fsu.edu/~burkardt/data/byu/byu.html):
//   parts vertices polygons edges          (line 1; anything after the fourth number is ignored)
//   first last                             (one polygon range per part)
//   x y z ...                              (vertices, often two per line in E12.5 fields that touch:
//                                           "1.00000E+00-1.00000E+00")
//   i j k -l ...                           (1-based, the last index of each polygon negated)
// Everything after the polygon list (movie.byu's scalars and displacements) is ignored.

// What is being read, spelled out only for an error: "vertex 5 of 8", "the header".
struct ByuPlace {
    const char* what;
    long long item = 0;
    long long of = 0;
    std::string text() const
    {
        return of ? std::string(what) + " " + std::to_string(item) + " of " + std::to_string(of) : std::string(what);
    }
};

// The numbers of a BYU file, read one at a time (what follows the geometry, such as movie.byu's
// data, is never scanned).
class ByuNumbers {
public:
    explicit ByuNumbers(const fs::path& path) : path_(path), text_(readFile(path)) {}

    // Bytes not yet read: each number takes at least one, which bounds what a header may claim.
    std::size_t bytesLeft() const { return text_.size() - pos_; }
    // The line of the next number (of the last one read at the end of the file).
    int line()
    {
        return skipSpace() ? line_ : lastLine_;
    }
    IoError error(int line, const std::string& message) const
    {
        return IoError(quoted(path_) + ":" + std::to_string(line) + ": " + message);
    }
    long long integer(const ByuPlace& place);
    double real(const ByuPlace& place);
    // Drops the rest of the current line (the header's extra fields, whatever they are).
    void skipRestOfLine()
    {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    }

private:
    bool skipSpace();
    std::string_view take(const ByuPlace& place);

    fs::path path_;
    std::string text_;
    std::size_t pos_ = 0;
    int line_ = 1;      // the line at pos_
    int lastLine_ = 1;  // the line of the last number read
};

bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isSpace(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

// True when a number (or junk) follows; counts the lines passed.
bool ByuNumbers::skipSpace()
{
    for (; pos_ < text_.size() && isSpace(text_[pos_]); ++pos_)
        if (text_[pos_] == '\n') ++line_;
    return pos_ < text_.size();
}

// The next number's text: [+-] digits [. digits] [eEdD [+-] digits]. Fortran's fixed-width
// fields may touch, so a number also ends where the next one's sign begins.
std::string_view ByuNumbers::take(const ByuPlace& place)
{
    if (!skipSpace()) throw error(lastLine_, "the file ends in " + place.text() + " (truncated?)");
    const std::size_t at = pos_, n = text_.size();
    std::size_t i = at, digits = 0;
    if (text_[i] == '+' || text_[i] == '-') ++i;
    for (; i < n && isDigit(text_[i]); ++i) ++digits;
    if (i < n && text_[i] == '.')
        for (++i; i < n && isDigit(text_[i]); ++i) ++digits;
    if (digits > 0 && i < n && std::strchr("eEdD", text_[i])) {
        std::size_t e = i + 1;
        if (e < n && (text_[e] == '+' || text_[e] == '-')) ++e;
        if (e < n && isDigit(text_[e])) {
            for (; e < n && isDigit(text_[e]); ++e) {}
            i = e;
        } else digits = 0;  // "1.0E" or "1.0Ex": not a number
    }
    if (digits == 0 || !(i >= n || isSpace(text_[i]) || text_[i] == '+' || text_[i] == '-')) {
        std::size_t end = at;
        while (end < n && end - at < 24 && !isSpace(text_[end])) ++end;
        throw error(line_, "expected a number in " + place.text() + ", got '" + text_.substr(at, end - at) + "'");
    }
    pos_ = i;
    lastLine_ = line_;
    return std::string_view(text_).substr(at, i - at);
}

long long ByuNumbers::integer(const ByuPlace& place)
{
    const std::string_view written = take(place);
    const std::string_view digits = written.front() == '+' ? written.substr(1) : written;
    long long value = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ec == std::errc::result_out_of_range) throw error(lastLine_, "'" + std::string(written) + "' is too large");
    if (ec != std::errc() || end != digits.data() + digits.size())
        throw error(lastLine_, "expected an integer in " + place.text() + ", got '" + std::string(written) + "'");
    return value;
}

double ByuNumbers::real(const ByuPlace& place)
{
    const std::string_view written = take(place);
    char buffer[64];
    if (written.size() >= sizeof buffer) throw error(lastLine_, "'" + std::string(written.substr(0, 24)) + "...' is too long");
    std::size_t n = 0;
    for (char c : written.front() == '+' ? written.substr(1) : written)
        buffer[n++] = c == 'd' || c == 'D' ? 'e' : c;  // Fortran's double-precision exponent
    double value = 0;
    const auto [end, ec] = std::from_chars(buffer, buffer + n, value);
    if (ec != std::errc() || end != buffer + n || !std::isfinite(value))
        throw error(lastLine_, "expected a number in " + place.text() + ", got '" + std::string(written) + "'");
    return value;
}

struct ByuHeader {
    long long parts = 0, vertices = 0, polygons = 0, edges = 0;
};

ByuHeader readByuHeader(ByuNumbers& in)
{
    ByuHeader h;
    const ByuPlace header{"the header"};
    const int line = in.line();
    h.parts = in.integer(header);
    h.vertices = in.integer(header);
    h.polygons = in.integer(header);
    h.edges = in.integer(header);
    if (in.line() == line) in.skipRestOfLine();
    if (h.parts < 1) throw in.error(line, "expected at least one part, got " + std::to_string(h.parts));
    if (h.vertices < 3) throw in.error(line, "expected at least 3 vertices, got " + std::to_string(h.vertices));
    if (h.polygons < 0 || h.edges < 0) throw in.error(line, "negative polygon or edge count");
    // Each part takes 2 numbers and each vertex 3, each at least a byte: a header that claims
    // more is corrupt, and must not make us allocate for it.
    const auto needed = static_cast<unsigned long long>(h.parts) * 2 + static_cast<unsigned long long>(h.vertices) * 3;
    if (needed > in.bytesLeft() || h.vertices > std::numeric_limits<std::uint32_t>::max())
        throw in.error(line, "the header declares " + std::to_string(h.vertices) + " vertices in " + std::to_string(h.parts) +
                                 " part(s), more than the remaining " + std::to_string(in.bytesLeft()) +
                                 " bytes can hold (truncated or corrupt)");
    for (long long p = 1; p <= h.parts; ++p) {
        const int at = in.line();
        const ByuPlace place{"the part list", p, h.parts};
        const long long first = in.integer(place), last = in.integer(place);
        if (first < 1 || last < first || last > h.polygons)
            throw in.error(at, "part " + std::to_string(p) + " covers polygons " + std::to_string(first) + ".." +
                                   std::to_string(last) + ", outside 1.." + std::to_string(h.polygons));
    }
    return h;
}

std::vector<glm::vec3> readByuVertices(ByuNumbers& in, const ByuHeader& h)
{
    std::vector<glm::vec3> vertices(static_cast<std::size_t>(h.vertices));
    for (std::size_t v = 0; v < vertices.size(); ++v) {
        const ByuPlace place{"vertex", static_cast<long long>(v) + 1, h.vertices};
        for (int a = 0; a < 3; ++a) vertices[v][a] = static_cast<float>(in.real(place));
    }
    return vertices;
}

std::vector<glm::uvec3> readByuPolygons(ByuNumbers& in, const ByuHeader& h)
{
    std::vector<glm::uvec3> triangles;
    std::vector<std::uint32_t> polygon;
    long long indices = 0;
    for (long long p = 1; p <= h.polygons; ++indices) {
        const int line = in.line();
        const long long index = in.integer(ByuPlace{"polygon", p, h.polygons});
        const long long vertex = index < 0 ? -index : index;
        if (vertex < 1 || vertex > h.vertices)
            throw in.error(line, "polygon " + std::to_string(p) + ": vertex index " + std::to_string(index) +
                                     " is outside 1.." + std::to_string(h.vertices) + " (1-based)");
        polygon.push_back(static_cast<std::uint32_t>(vertex - 1));
        if (index > 0) continue;
        if (polygon.size() < 3)
            throw in.error(line, "polygon " + std::to_string(p) + " has " + std::to_string(polygon.size()) +
                                     " vertices; at least 3 are needed");
        addFan(polygon, triangles);
        polygon.clear();
        ++p;
    }
    if (h.edges != 0 && indices != h.edges)
        throw in.error(in.line(), "the header declares " + std::to_string(h.edges) + " polygon indices (edges), the " +
                                      std::to_string(h.polygons) + " polygons hold " + std::to_string(indices));
    return triangles;
}

// name.byu -> name-<kind>.byu beside it.
fs::path byuSidecar(const fs::path& surface, const std::string& kind)
{
    return surface.parent_path() / (surface.stem().string() + "-" + kind + surface.extension().string());
}

// A sidecar's vertex triplets; its polygons are not read.
std::vector<glm::vec3> readSidecar(const fs::path& surface, const std::string& kind, std::size_t expected)
{
    const fs::path path = byuSidecar(surface, kind);
    std::error_code ec;
    if (!fs::exists(path, ec)) return {};
    ByuNumbers in(path);
    const ByuHeader h = readByuHeader(in);
    if (static_cast<std::size_t>(h.vertices) != expected)
        throw IoError(quoted(path) + ": " + std::to_string(h.vertices) + " vertices, but " + quoted(surface.filename()) +
                      " has " + std::to_string(expected) + " (a sidecar holds one triplet per surface vertex)");
    return readByuVertices(in, h);
}

Mesh readByu(const fs::path& path)
{
    ByuNumbers in(path);
    const ByuHeader h = readByuHeader(in);
    Mesh m;
    m.positions = readByuVertices(in, h);
    m.triangles = readByuPolygons(in, h);
    if (m.triangles.empty()) throw IoError(quoted(path) + ": no polygons with an area");
    orientTriangles(m);
    const std::size_t n = m.positions.size();
    m.normals = readSidecar(path, "normals", n);
    m.uvt = readSidecar(path, "uvt", n);
    m.medial = readSidecar(path, "mpos", n);
    // The seed's order: explicit normals, else the spokes, else face averages (L7378-7383).
    if (m.normals.empty() && !m.medial.empty()) m.normalsFromSpokes();
    fillMissingNormals(m);
    return m;
}

// ---------------------------------------------------------------------------------------------
// OBJ, PLY, STL, OFF through OpenMesh.

using OmMesh = OpenMesh::TriMesh_ArrayKernelT<>;

// OpenMesh reports problems on its own streams (omerr, omlog), by default to the console. While
// alive, this collects them instead, so they can go into the error message. The streams are
// process-wide: this assumes one mesh read or write at a time (the evaluator is sequential).
// OpenMesh's disconnect() does not free its small forwarding object: a few bytes per use.
class OpenMeshMessages {
public:
    OpenMeshMessages()
    {
        for (OpenMesh::mostream* s : {&omerr(), &omlog(), &omout()}) {
            s->flush();
            s->connect(text_);
            for (std::ostream* console : {&std::cerr, &std::clog, &std::cout})
                if (s->disconnect(*console)) restore_.push_back({s, console});
        }
    }
    ~OpenMeshMessages()
    {
        for (OpenMesh::mostream* s : {&omerr(), &omlog(), &omout()}) {
            s->flush();
            s->disconnect(text_);
        }
        for (auto [s, console] : restore_) s->connect(*console);
    }
    OpenMeshMessages(const OpenMeshMessages&) = delete;
    OpenMeshMessages& operator=(const OpenMeshMessages&) = delete;

    std::string text()
    {
        for (OpenMesh::mostream* s : {&omerr(), &omlog(), &omout()}) s->flush();
        return text_.str();
    }
    std::size_t count(const std::string& phrase)
    {
        const std::string all = text();
        std::size_t n = 0;
        for (std::size_t at = all.find(phrase); at != std::string::npos; at = all.find(phrase, at + 1)) ++n;
        return n;
    }
    // The messages on one line, for an error: " (OpenMesh: a; b)" or "".
    std::string summary()
    {
        std::vector<std::string> lines;
        for (const std::string& line : split(text(), '\n'))
            if (!line.empty() && lines.size() < 3) lines.push_back(line);
        return lines.empty() ? "" : " (OpenMesh: " + join(lines, "; ") + ")";
    }

private:
    std::ostringstream text_;
    std::vector<std::pair<OpenMesh::mostream*, std::ostream*>> restore_;
};

// The element counts a PLY or OFF header declares, read before OpenMesh so that a corrupt
// header cannot make it reserve gigabytes; -1 where the format has none or the header is odd
// (OpenMesh then reports it).
struct DeclaredCounts {
    long long vertices = -1;
    long long faces = -1;
};

DeclaredCounts plyCounts(std::istream& in)
{
    DeclaredCounts counts;
    std::string line;
    for (int n = 0; n < 1000 && std::getline(in, line) && line.rfind("end_header", 0) != 0; ++n) {
        std::istringstream words(line);
        std::string keyword, element;
        long long count = -1;
        if (words >> keyword >> element >> count && keyword == "element") {
            if (element == "vertex") counts.vertices = count;
            if (element == "face") counts.faces = count;
        }
    }
    return counts;
}

DeclaredCounts offCounts(std::istream& in)
{
    DeclaredCounts counts;
    std::string word;
    if (!(in >> word) || word.find("OFF") == std::string::npos) return counts;
    // Comments may follow the keyword line.
    std::string line;
    while (std::getline(in, line)) {
        const auto first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos || line[first] == '#') continue;
        std::istringstream numbers(line);
        if (!(numbers >> counts.vertices >> counts.faces)) counts = {};
        break;
    }
    return counts;
}

DeclaredCounts declaredCounts(const fs::path& path, const std::string& ext)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) throw IoError(quoted(path) + ": cannot open");
    DeclaredCounts counts = ext == ".ply" ? plyCounts(in) : ext == ".off" ? offCounts(in) : DeclaredCounts{};
    std::error_code ec;
    const auto bytes = static_cast<long long>(fs::file_size(path, ec));
    // Every vertex and face takes at least a byte.
    if (counts.vertices < -1 || counts.faces < -1 || std::max(counts.vertices, 0LL) + std::max(counts.faces, 0LL) > bytes)
        throw IoError(quoted(path) + ": the header declares " + std::to_string(counts.vertices) + " vertices and " +
                      std::to_string(counts.faces) + " faces, more than a " + std::to_string(bytes) +
                      "-byte file can hold (truncated or corrupt)");
    return counts;
}

// Positions, normals (as OpenMesh holds them; zero where the file had none) and fanned faces.
Mesh fromOpenMesh(const OmMesh& om)
{
    Mesh m;
    m.positions.reserve(om.n_vertices());
    for (const auto v : om.vertices()) {
        const auto& p = om.point(v);
        m.positions.push_back({p[0], p[1], p[2]});
        const auto& n = om.normal(v);
        m.normals.push_back({n[0], n[1], n[2]});
    }
    m.triangles.reserve(om.n_faces());
    for (const auto f : om.faces()) {
        std::vector<std::uint32_t> polygon;
        for (const auto v : om.fv_range(f)) polygon.push_back(static_cast<std::uint32_t>(v.idx()));
        addFan(polygon, m.triangles);
    }
    return m;
}

Mesh readWithOpenMesh(const fs::path& path, const std::string& ext)
{
    const DeclaredCounts declared = declaredCounts(path, ext);
    OmMesh om;
    om.request_vertex_normals();
    OpenMesh::IO::Options options = OpenMesh::IO::Options::VertexNormal;
    OpenMeshMessages messages;
    bool ok = false;
    try {
        ok = OpenMesh::IO::read_mesh(om, path.string(), options);
    } catch (const std::exception& e) {
        throw IoError(quoted(path) + ": cannot read (" + e.what() + ")");
    }
    if (!ok) throw IoError(quoted(path) + ": not a readable " + ext.substr(1) + " file" + messages.summary());
    // OpenMesh skips faces with bad indices with only a message: that is a corrupt file.
    if (messages.count("invalid vertex index") > 0)
        throw IoError(quoted(path) + ": a face refers to a vertex that does not exist" + messages.summary());
    // Faces with a repeated vertex are dropped as degenerate; any other shortfall is corruption.
    const auto dropped = static_cast<long long>(messages.count("equal vertices"));
    if (declared.faces >= 0 && static_cast<long long>(om.n_faces()) + dropped < declared.faces)
        throw IoError(quoted(path) + ": the header declares " + std::to_string(declared.faces) + " faces, " +
                      std::to_string(om.n_faces()) + " could be read (corrupt or truncated)" + messages.summary());
    // STL's normals are per facet (and often zero): always recompute them.
    const bool fileNormals = options.check(OpenMesh::IO::Options::VertexNormal) && ext != ".stl";
    Mesh m = fromOpenMesh(om);
    if (!fileNormals) m.normals.clear();
    if (m.triangles.empty()) throw IoError(quoted(path) + ": no triangles" + messages.summary());
    fillMissingNormals(m);
    return m;
}

void writeWithOpenMesh(const Mesh& mesh, const fs::path& path, MeshEncoding encoding)
{
    OmMesh om;
    om.request_vertex_normals();
    std::vector<OmMesh::VertexHandle> handles;
    handles.reserve(mesh.positions.size());
    const auto addVertex = [&](std::uint32_t i) {
        const auto h = om.add_vertex(OmMesh::Point(mesh.positions[i].x, mesh.positions[i].y, mesh.positions[i].z));
        om.set_normal(h, OmMesh::Normal(mesh.normals[i].x, mesh.normals[i].y, mesh.normals[i].z));
        return h;
    };
    for (std::uint32_t i = 0; i < mesh.positions.size(); ++i) handles.push_back(addVertex(i));
    OpenMeshMessages messages;
    for (const auto& t : mesh.triangles) {
        // A halfedge mesh refuses faces that would make an edge or vertex non-manifold; such a
        // face gets its own copies of its vertices (as OpenMesh's own importer does).
        if (om.add_face(handles[t.x], handles[t.y], handles[t.z]).is_valid()) continue;
        om.add_face(addVertex(t.x), addVertex(t.y), addVertex(t.z));
    }
    OpenMesh::IO::Options options = OpenMesh::IO::Options::VertexNormal;
    if (encoding == MeshEncoding::Binary) options += OpenMesh::IO::Options::Binary;
    writeThroughTemporary(path, [&](const fs::path& temp) {
        // 9 significant digits: a float survives the ASCII round trip exactly.
        if (!OpenMesh::IO::write_mesh(om, temp.string(), options, 9))
            throw IoError(quoted(path) + ": cannot write" + messages.summary());
    });
}

// ---------------------------------------------------------------------------------------------
// glTF 2.0 through tinygltf.

// Images are not needed for geometry: accept them without decoding.
bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*)
{
    return true;
}

class GltfReader {
public:
    GltfReader(const tinygltf::Model& model, const fs::path& path) : model_(model), path_(path) {}

    Mesh read();

private:
    struct View {
        const unsigned char* data = nullptr;
        std::size_t count = 0;
        std::size_t stride = 0;
    };
    View view(int accessor, int type, const std::vector<int>& componentTypes, const std::string& what) const;
    std::vector<glm::vec3> vec3s(int accessor, const std::string& what) const;
    std::vector<std::uint32_t> indices(int accessor) const;
    void addNode(int node, const glm::dmat4& parent, int depth);
    void addMesh(int mesh, const glm::dmat4& transform);
    void addPrimitive(const tinygltf::Primitive& p, const glm::dmat4& transform);
    bool attribute(const tinygltf::Primitive& p, const std::string& name, std::vector<glm::vec3>& out, std::size_t n) const;
    IoError error(const std::string& message) const { return IoError(quoted(path_) + ": " + message); }

    const tinygltf::Model& model_;
    fs::path path_;
    Mesh mesh_;
    bool allNormals_ = true, allUvt_ = true, allMedial_ = true;
};

// A bounds-checked window on an accessor's bytes.
GltfReader::View GltfReader::view(int index, int type, const std::vector<int>& componentTypes, const std::string& what) const
{
    if (index < 0 || static_cast<std::size_t>(index) >= model_.accessors.size())
        throw error(what + ": accessor " + std::to_string(index) + " does not exist");
    const tinygltf::Accessor& a = model_.accessors[static_cast<std::size_t>(index)];
    if (a.type != type || std::find(componentTypes.begin(), componentTypes.end(), a.componentType) == componentTypes.end())
        throw error(what + ": unsupported accessor layout (type " + std::to_string(a.type) + ", component type " +
                    std::to_string(a.componentType) + ")");
    if (a.sparse.isSparse) throw error(what + ": sparse accessors are not supported");
    if (a.bufferView < 0 || static_cast<std::size_t>(a.bufferView) >= model_.bufferViews.size())
        throw error(what + ": accessor " + std::to_string(index) + " has no buffer view");
    const tinygltf::BufferView& v = model_.bufferViews[static_cast<std::size_t>(a.bufferView)];
    if (v.buffer < 0 || static_cast<std::size_t>(v.buffer) >= model_.buffers.size())
        throw error(what + ": buffer view " + std::to_string(a.bufferView) + " names a missing buffer");
    const std::vector<unsigned char>& bytes = model_.buffers[static_cast<std::size_t>(v.buffer)].data;
    const std::size_t element = static_cast<std::size_t>(tinygltf::GetComponentSizeInBytes(a.componentType)) *
                                static_cast<std::size_t>(tinygltf::GetNumComponentsInType(a.type));
    View out;
    out.count = a.count;
    out.stride = v.byteStride ? v.byteStride : element;
    // Every number here comes from the file: compare without overflowing.
    bool fits = v.byteOffset <= bytes.size() && v.byteLength <= bytes.size() - v.byteOffset && out.stride >= element &&
                a.byteOffset <= v.byteLength;
    const std::size_t available = fits ? v.byteLength - a.byteOffset : 0;
    if (fits && a.count > 0) fits = available >= element && (available - element) / out.stride >= a.count - 1;
    if (!fits) throw error(what + ": accessor " + std::to_string(index) + " reaches past the end of its buffer");
    const std::size_t start = v.byteOffset + a.byteOffset;
    out.data = bytes.data() + start;
    return out;
}

std::vector<glm::vec3> GltfReader::vec3s(int accessor, const std::string& what) const
{
    const View v = view(accessor, TINYGLTF_TYPE_VEC3, {TINYGLTF_COMPONENT_TYPE_FLOAT}, what);
    std::vector<glm::vec3> out(v.count);
    for (std::size_t i = 0; i < v.count; ++i) std::memcpy(&out[i], v.data + i * v.stride, sizeof(glm::vec3));
    return out;
}

std::vector<std::uint32_t> GltfReader::indices(int accessor) const
{
    const View v = view(accessor, TINYGLTF_TYPE_SCALAR,
                        {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                         TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT},
                        "indices");
    const int type = model_.accessors[static_cast<std::size_t>(accessor)].componentType;
    std::vector<std::uint32_t> out(v.count);
    for (std::size_t i = 0; i < v.count; ++i) {
        const unsigned char* at = v.data + i * v.stride;
        if (type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) out[i] = *at;
        else if (type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
            std::uint16_t s;
            std::memcpy(&s, at, 2);
            out[i] = s;
        } else std::memcpy(&out[i], at, 4);
    }
    return out;
}

// An optional per-vertex vec3 attribute; false (and zeros, to keep counts aligned) when absent.
bool GltfReader::attribute(const tinygltf::Primitive& p, const std::string& name, std::vector<glm::vec3>& out,
                           std::size_t n) const
{
    const auto it = p.attributes.find(name);
    std::vector<glm::vec3> values = it == p.attributes.end() ? std::vector<glm::vec3>(n) : vec3s(it->second, name);
    if (values.size() != n) throw error(name + " has " + std::to_string(values.size()) + " values for " + std::to_string(n) + " positions");
    out.insert(out.end(), values.begin(), values.end());
    return it != p.attributes.end();
}

// Triangles, strips and fans; points and lines carry no surface and are skipped.
std::vector<glm::uvec3> primitiveTriangles(int mode, const std::vector<std::uint32_t>& v)
{
    std::vector<glm::uvec3> out;
    const auto add = [&out](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        if (a != b && b != c && a != c) out.push_back({a, b, c});
    };
    if (mode == TINYGLTF_MODE_TRIANGLES)
        for (std::size_t i = 0; i + 2 < v.size(); i += 3) add(v[i], v[i + 1], v[i + 2]);
    if (mode == TINYGLTF_MODE_TRIANGLE_STRIP)  // odd triangles swap their first two to keep the winding
        for (std::size_t i = 0; i + 2 < v.size(); ++i) add(v[i + (i % 2)], v[i + 1 - (i % 2)], v[i + 2]);
    if (mode == TINYGLTF_MODE_TRIANGLE_FAN)
        for (std::size_t i = 1; i + 1 < v.size(); ++i) add(v[0], v[i], v[i + 1]);
    return out;
}

void GltfReader::addPrimitive(const tinygltf::Primitive& p, const glm::dmat4& transform)
{
    if (p.mode != TINYGLTF_MODE_TRIANGLES && p.mode != TINYGLTF_MODE_TRIANGLE_STRIP && p.mode != TINYGLTF_MODE_TRIANGLE_FAN)
        return;
    const auto position = p.attributes.find("POSITION");
    if (position == p.attributes.end()) throw error("a triangle primitive without POSITION");
    const std::vector<glm::vec3> positions = vec3s(position->second, "POSITION");
    const std::size_t n = positions.size(), base = mesh_.positions.size();
    std::vector<std::uint32_t> order(n);
    if (p.indices >= 0) order = indices(p.indices);
    else std::iota(order.begin(), order.end(), 0u);
    for (std::uint32_t i : order)
        if (i >= n) throw error("index " + std::to_string(i) + " is outside the primitive's " + std::to_string(n) + " vertices");

    const glm::dmat3 linear(transform);
    const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(linear));
    const bool mirrored = glm::determinant(linear) < 0;  // a mirror turns the winding inside out
    const auto point = [&transform](const glm::vec3& p) { return glm::vec3(transform * glm::dvec4(p, 1.0)); };
    for (const auto& q : positions) mesh_.positions.push_back(point(q));
    allNormals_ = attribute(p, "NORMAL", mesh_.normals, n) && allNormals_;
    allUvt_ = attribute(p, "_UVT", mesh_.uvt, n) && allUvt_;
    allMedial_ = attribute(p, "_MEDIAL", mesh_.medial, n) && allMedial_;
    for (std::size_t i = base; i < mesh_.positions.size(); ++i) {
        mesh_.normals[i] = glm::vec3(normalMatrix * glm::dvec3(mesh_.normals[i]));
        mesh_.medial[i] = point(mesh_.medial[i]);
    }
    for (glm::uvec3 t : primitiveTriangles(p.mode, order)) {
        if (mirrored) std::swap(t.y, t.z);
        mesh_.triangles.push_back(t + glm::uvec3(static_cast<std::uint32_t>(base)));
    }
}

void GltfReader::addMesh(int index, const glm::dmat4& transform)
{
    if (index < 0 || static_cast<std::size_t>(index) >= model_.meshes.size())
        throw error("a node refers to mesh " + std::to_string(index) + ", which does not exist");
    for (const auto& p : model_.meshes[static_cast<std::size_t>(index)].primitives) addPrimitive(p, transform);
}

// The node's local transform: its matrix, else translation * rotation * scale.
glm::dmat4 localTransform(const tinygltf::Node& n)
{
    if (n.matrix.size() == 16) {
        glm::dmat4 m;
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) m[c][r] = n.matrix[static_cast<std::size_t>(c * 4 + r)];  // column-major, as glm
        return m;
    }
    glm::dmat4 m(1.0);
    if (n.translation.size() == 3) m = glm::translate(m, glm::dvec3(n.translation[0], n.translation[1], n.translation[2]));
    if (n.rotation.size() == 4)  // glTF stores (x, y, z, w); glm's constructor takes w first
        m = m * glm::mat4_cast(glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]));
    if (n.scale.size() == 3) m = glm::scale(m, glm::dvec3(n.scale[0], n.scale[1], n.scale[2]));
    return m;
}

void GltfReader::addNode(int index, const glm::dmat4& parent, int depth)
{
    // glTF's node hierarchy is a forest; a deeper chain means a cycle in a corrupt file.
    if (depth > 256) throw error("the node hierarchy is deeper than 256 (a cycle?)");
    if (index < 0 || static_cast<std::size_t>(index) >= model_.nodes.size())
        throw error("a scene refers to node " + std::to_string(index) + ", which does not exist");
    const tinygltf::Node& n = model_.nodes[static_cast<std::size_t>(index)];
    const glm::dmat4 transform = parent * localTransform(n);
    if (n.mesh >= 0) addMesh(n.mesh, transform);
    for (int child : n.children) addNode(child, transform, depth + 1);
}

Mesh GltfReader::read()
{
    // The default scene's nodes with their transforms; a file without scenes: every mesh as is.
    if (!model_.scenes.empty()) {
        const std::size_t scene = model_.defaultScene >= 0 ? static_cast<std::size_t>(model_.defaultScene) : 0;
        if (scene >= model_.scenes.size()) throw error("the default scene does not exist");
        for (int node : model_.scenes[scene].nodes) addNode(node, glm::dmat4(1.0), 0);
    } else {
        for (std::size_t i = 0; i < model_.meshes.size(); ++i) addMesh(static_cast<int>(i), glm::dmat4(1.0));
    }
    if (mesh_.triangles.empty()) throw error("no triangle primitives");
    if (!allNormals_) mesh_.normals.clear();
    if (!allUvt_) mesh_.uvt.clear();
    if (!allMedial_) mesh_.medial.clear();
    fillMissingNormals(mesh_);
    return std::move(mesh_);
}

Mesh readGltf(const fs::path& path, const std::string& ext)
{
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(skipImage, nullptr);
    tinygltf::Model model;
    std::string err, warn;
    bool ok = false;
    try {
        ok = ext == ".glb" ? loader.LoadBinaryFromFile(&model, &err, &warn, path.string())
                           : loader.LoadASCIIFromFile(&model, &err, &warn, path.string());
    } catch (const std::exception& e) {
        err = e.what();
    }
    if (!ok) {
        const auto lines = split(err, '\n');
        throw IoError(quoted(path) + ": not a readable glTF file" + (lines.empty() || lines[0].empty() ? "" : " (" + lines[0] + ")"));
    }
    return GltfReader(model, path).read();
}

// Appends `count` elements (tightly packed, `bytes` in all) as a buffer view and an accessor;
// returns the accessor's index.
int appendAccessor(tinygltf::Model& model, const void* data, std::size_t bytes, std::size_t count, int type,
                   int componentType, int target)
{
    auto& buffer = model.buffers[0].data;
    while (buffer.size() % 4) buffer.push_back(0);  // glTF wants every accessor 4-byte aligned
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buffer.size();
    view.byteLength = bytes;
    view.target = target;
    const auto* raw = static_cast<const unsigned char*>(data);
    buffer.insert(buffer.end(), raw, raw + bytes);
    model.bufferViews.push_back(view);
    tinygltf::Accessor accessor;
    accessor.bufferView = static_cast<int>(model.bufferViews.size() - 1);
    accessor.type = type;
    accessor.componentType = componentType;
    accessor.count = count;
    model.accessors.push_back(accessor);
    return static_cast<int>(model.accessors.size() - 1);
}

tinygltf::Model gltfModel(const Mesh& mesh)
{
    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = "MGR " MGR_VERSION;
    model.buffers.resize(1);
    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    const auto vec3 = [&](const std::vector<glm::vec3>& values) {
        return appendAccessor(model, values.data(), values.size() * sizeof(glm::vec3), values.size(), TINYGLTF_TYPE_VEC3,
                              TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TARGET_ARRAY_BUFFER);
    };
    primitive.attributes["POSITION"] = vec3(mesh.positions);
    auto& position = model.accessors.back();  // the spec requires POSITION's bounds
    const glm::vec3 lo = mesh.boundsMin(), hi = mesh.boundsMax();
    position.minValues = {lo.x, lo.y, lo.z};
    position.maxValues = {hi.x, hi.y, hi.z};
    primitive.attributes["NORMAL"] = vec3(mesh.normals);
    // Application-specific attributes start with an underscore (glTF 2.0, 3.7.2.1).
    if (!mesh.uvt.empty()) primitive.attributes["_UVT"] = vec3(mesh.uvt);
    if (!mesh.medial.empty()) primitive.attributes["_MEDIAL"] = vec3(mesh.medial);
    primitive.indices = appendAccessor(model, mesh.triangles.data(), mesh.triangles.size() * sizeof(glm::uvec3),
                                       mesh.triangles.size() * 3, TINYGLTF_TYPE_SCALAR,
                                       TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    tinygltf::Mesh gltfMesh;
    gltfMesh.primitives.push_back(primitive);
    model.meshes.push_back(gltfMesh);
    tinygltf::Node node;
    node.mesh = 0;
    model.nodes.push_back(node);
    tinygltf::Scene scene;
    scene.nodes = {0};
    model.scenes.push_back(scene);
    model.defaultScene = 0;
    return model;
}

void writeGltf(const Mesh& mesh, const fs::path& path, const std::string& ext)
{
    const tinygltf::Model model = gltfModel(mesh);
    writeThroughTemporary(path, [&](const fs::path& temp) {
        std::ofstream out(temp, std::ios::binary);
        tinygltf::TinyGLTF writer;
        const bool binary = ext == ".glb";
        // .gltf: one JSON file, its buffer embedded as a base64 data URI.
        if (!out || !writer.WriteGltfSceneToStream(&model, out, !binary, binary) || !out.flush())
            throw IoError(quoted(path) + ": cannot write");
    });
}

}  // namespace

// ---------------------------------------------------------------------------------------------

const std::vector<std::string>& meshReadExtensions()
{
    static const std::vector<std::string> kExtensions{".obj", ".ply", ".stl", ".off", ".gltf", ".glb", ".byu"};
    return kExtensions;
}

const std::vector<std::string>& meshWriteExtensions()
{
    static const std::vector<std::string> kExtensions{".ply", ".gltf", ".glb"};
    return kExtensions;
}

std::string meshExtension(const fs::path& path)
{
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

Mesh readMesh(const fs::path& path)
{
    const std::string ext = meshExtension(path);
    const auto& known = meshReadExtensions();
    if (std::find(known.begin(), known.end(), ext) == known.end())
        throw IoError(quoted(path) + ": unsupported mesh format '" + ext + "' (supported: " + join(known, ", ") + ")");
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) throw IoError(quoted(path) + ": no such file");
    Mesh m = ext == ".byu" ? readByu(path) : ext == ".gltf" || ext == ".glb" ? readGltf(path, ext) : readWithOpenMesh(path, ext);
    // Whatever the reader let through, consumers get finite positions and valid indices.
    for (std::size_t i = 0; i < m.positions.size(); ++i)
        if (!std::isfinite(m.positions[i].x) || !std::isfinite(m.positions[i].y) || !std::isfinite(m.positions[i].z))
            throw IoError(quoted(path) + ": vertex " + std::to_string(i + 1) + " has a coordinate that is not a finite number");
    for (const auto& t : m.triangles)
        if (std::max({t.x, t.y, t.z}) >= m.positions.size())
            throw IoError(quoted(path) + ": a triangle refers to a vertex that does not exist");
    return m;
}

void writeMesh(const Mesh& mesh, const fs::path& path, MeshEncoding encoding)
{
    const std::string ext = meshExtension(path);
    const auto& known = meshWriteExtensions();
    if (std::find(known.begin(), known.end(), ext) == known.end())
        throw IoError(quoted(path) + ": cannot write meshes as '" + ext + "' (supported: " + join(known, ", ") + ")");
    checkConsistent(mesh, path);
    const Mesh* out = &mesh;
    Mesh withNormals;
    if (mesh.normals.size() != mesh.positions.size()) {
        withNormals = mesh;
        withNormals.computeNormals();
        out = &withNormals;
    }
    if (ext == ".ply") writeWithOpenMesh(*out, path, encoding);
    else writeGltf(*out, path, ext);
}

// ---------------------------------------------------------------------------------------------
// Orientation: triangles meet along undirected edges; two triangles that agree traverse their
// shared edge in opposite directions.

namespace {
struct HalfEdge {
    std::uint64_t key;       // (min vertex << 32) | max vertex
    std::uint32_t triangle;
    bool forward;            // traversed from min to max
};

std::vector<HalfEdge> halfEdges(const Mesh& m)
{
    std::vector<HalfEdge> edges;
    edges.reserve(m.triangles.size() * 3);
    for (std::uint32_t t = 0; t < m.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = m.triangles[t][k], b = m.triangles[t][(k + 1) % 3];
            edges.push_back({(std::uint64_t{std::min(a, b)} << 32) | std::max(a, b), t, a < b});
        }
    std::sort(edges.begin(), edges.end(), [](const HalfEdge& x, const HalfEdge& y) { return x.key < y.key; });
    return edges;
}

// Six times the signed volume the triangles enclose, measured from `origin` (for precision).
double signedVolume6(const Mesh& m, const std::vector<std::uint32_t>& triangles, const glm::dvec3& origin)
{
    double v = 0;
    for (std::uint32_t t : triangles) {
        const glm::dvec3 a = glm::dvec3(m.positions[m.triangles[t].x]) - origin;
        const glm::dvec3 b = glm::dvec3(m.positions[m.triangles[t].y]) - origin;
        const glm::dvec3 c = glm::dvec3(m.positions[m.triangles[t].z]) - origin;
        v += glm::dot(a, glm::cross(b, c));
    }
    return v;
}
}  // namespace

bool isClosed(const Mesh& mesh)
{
    const auto edges = halfEdges(mesh);
    for (std::size_t i = 0; i < edges.size();) {
        std::size_t j = i;
        while (j < edges.size() && edges[j].key == edges[i].key) ++j;
        if (j - i != 2) return false;
        i = j;
    }
    return !edges.empty();
}

namespace {
// Triangles that share an edge with exactly one other triangle, and whether the pair disagrees;
// a triangle with an edge used once or more than twice touches a boundary.
struct Adjacency {
    std::vector<std::vector<std::pair<std::uint32_t, bool>>> neighbours;
    std::vector<bool> boundary;
};

Adjacency adjacency(const Mesh& mesh)
{
    Adjacency a;
    a.neighbours.resize(mesh.triangles.size());
    a.boundary.assign(mesh.triangles.size(), false);
    const auto edges = halfEdges(mesh);
    for (std::size_t i = 0; i < edges.size();) {
        std::size_t j = i;
        while (j < edges.size() && edges[j].key == edges[i].key) ++j;
        if (j - i == 2) {
            const bool disagree = edges[i].forward == edges[i + 1].forward;
            a.neighbours[edges[i].triangle].push_back({edges[i + 1].triangle, disagree});
            a.neighbours[edges[i + 1].triangle].push_back({edges[i].triangle, disagree});
        } else {
            for (std::size_t k = i; k < j; ++k) a.boundary[edges[k].triangle] = true;
        }
        i = j;
    }
    return a;
}

// The connected piece around `seed`, breadth-first, with `flip` set (0 or 1) for each of its
// triangles so that they agree with the seed's winding. A non-orientable piece keeps the first
// choice made for each triangle. Returns the piece and whether it is closed.
std::pair<std::vector<std::uint32_t>, bool> orientPiece(const Adjacency& a, std::uint32_t seed, std::vector<signed char>& flip)
{
    std::vector<std::uint32_t> piece{seed};
    flip[seed] = 0;
    bool closed = true;
    for (std::size_t q = 0; q < piece.size(); ++q) {
        const std::uint32_t t = piece[q];
        closed = closed && !a.boundary[t];
        for (const auto& [u, disagree] : a.neighbours[t])
            if (flip[u] < 0) {
                flip[u] = static_cast<signed char>(flip[t] ^ (disagree ? 1 : 0));
                piece.push_back(u);
            }
    }
    return {piece, closed};
}
}  // namespace

std::size_t orientTriangles(Mesh& mesh)
{
    const Adjacency a = adjacency(mesh);
    std::vector<signed char> flip(mesh.triangles.size(), -1);  // -1: not reached yet
    std::size_t flipped = 0;
    // Each piece starts from its first triangle in file order.
    for (std::uint32_t seed = 0; seed < mesh.triangles.size(); ++seed) {
        if (flip[seed] >= 0) continue;
        const auto [piece, closed] = orientPiece(a, seed, flip);
        for (std::uint32_t t : piece)
            if (flip[t]) std::swap(mesh.triangles[t].y, mesh.triangles[t].z);
        // A closed piece faces out when it encloses a positive volume. (A cavity inside another
        // piece would be turned outward too; the seed's shapes have none.)
        const bool inward = closed && signedVolume6(mesh, piece, mesh.positions[mesh.triangles[seed].x]) < 0;
        for (std::uint32_t t : piece) {
            if (inward) {
                std::swap(mesh.triangles[t].y, mesh.triangles[t].z);
                flip[t] = static_cast<signed char>(!flip[t]);
            }
            flipped += flip[t] ? 1 : 0;
        }
    }
    return flipped;
}

}  // namespace mgr
