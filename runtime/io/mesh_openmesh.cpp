// OBJ, PLY and STL through OpenMesh, with what it would crash on (PLY headers, OBJ faces, binary STL NaNs) checked first.
#include "runtime/io/mesh_formats.h"

// OpenMesh's IO header must come before its mesh kernels (it registers the readers).
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>

#include "runtime/engine/scene_error.h"
#include "runtime/io/mesh_io.h"
#include "runtime/base/paths.h"
#include "runtime/base/text.h"

namespace mgr::mesh_io {

namespace fs = std::filesystem;

namespace {

using OmMesh = OpenMesh::TriMesh_ArrayKernelT<>;

// OpenMesh reports problems on its own streams (omerr, omlog, omout), by default to the console.
// They are sent once, for the whole process, to one text buffer instead (OpenMesh frees no
// target it disconnects, so connecting per read leaked). A reader's scope starts the buffer
// empty and reads what OpenMesh said during it, to go into the error message. This assumes one
// mesh read or write at a time (the evaluator is sequential).
std::ostringstream& openMeshText()
{
    static std::ostringstream text;
    static const bool connected = [] {
        for (OpenMesh::mostream* s : {&omerr(), &omlog(), &omout()}) {
            s->flush();
            s->connect(text);
            for (std::ostream* console : {&std::cerr, &std::clog, &std::cout}) s->disconnect(*console);
        }
        return true;
    }();
    (void)connected;
    return text;
}

class OpenMeshMessages {
public:
    OpenMeshMessages() : text_(openMeshText())
    {
        for (OpenMesh::mostream* s : {&omerr(), &omlog(), &omout()}) s->flush();
        text_.str("");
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
    std::ostringstream& text_;
    std::vector<std::pair<OpenMesh::mostream*, std::ostream*>> restore_;
};

// The element counts a PLY or OFF header declares, read before OpenMesh so that a corrupt
// header cannot make it reserve gigabytes; -1 where the format has none or the header is odd
// (OpenMesh then reports it).
struct DeclaredCounts {
    long long vertices = -1;
    long long faces = -1;
};

const std::vector<std::string>& plyTypes()
{
    static const std::vector<std::string> types = {"char", "uchar", "short", "ushort", "int", "uint", "float", "double",
                                                   "int8", "uint8", "int16", "uint16", "int32", "uint32", "float32", "float64"};
    return types;
}

// The rest of a property line: a scalar type and a name, or "list", two scalar types and a name.
// OpenMesh loops for ever on some types it does not know.
bool plyProperty(std::istringstream& words)
{
    auto known = [](const std::string& type) { return std::find(plyTypes().begin(), plyTypes().end(), type) != plyTypes().end(); };
    std::string type, name;
    if (!(words >> type)) return false;
    if (type == "list") {
        std::string count, item;
        if (!(words >> count >> item) || !known(count) || !known(item)) return false;
    } else if (!known(type)) {
        return false;
    }
    return static_cast<bool>(words >> name);
}

// A PLY header, checked line by line before OpenMesh reads it (its reader crashes on some
// malformed headers, e.g. a property before any element): "ply", one "format", then
// comment, obj_info, element NAME COUNT and property lines, then end_header. Returns the
// counts; throws IoError naming the line.
DeclaredCounts plyCounts(std::istream& in, const fs::path& path)
{
    DeclaredCounts counts;
    auto fail = [&](int n, const std::string& what) { return IoError(quoted(path) + ":" + std::to_string(n) + ": " + what); };
    std::string line;
    bool format = false, element = false, ended = false, ascii = false;
    int n = 0;
    for (; !ended && n < 1000 && std::getline(in, line); ++n) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        // OpenMesh splits the header's words differently and loops for ever on a vertical tab
        // between two of them (found by fuzzing): a header is printable text.
        const auto control = std::find_if(line.begin(), line.end(), [](unsigned char c) { return (c < 0x20 && c != '\t') || c == 0x7f; });
        if (control != line.end()) {
            char code[8];
            std::snprintf(code, sizeof code, "0x%02X", static_cast<unsigned char>(*control));
            throw fail(n + 1, std::string("a control character (byte ") + code + ") in the header");
        }
        std::istringstream words(line);
        std::string keyword;
        words >> keyword;
        if (n == 0) {
            if (keyword != "ply") throw fail(1, "a PLY file starts with 'ply'");
        } else if (keyword == "format") {
            std::string kind, version;
            words >> kind >> version;
            // OpenMesh reads the version as a number and loops for ever on one that is not.
            if (format || (kind != "ascii" && kind != "binary_little_endian" && kind != "binary_big_endian") ||
                (version != "1.0" && version != "1"))
                throw fail(n + 1, "expected one 'format ascii|binary_little_endian|binary_big_endian 1.0'");
            format = true;
            ascii = kind == "ascii";
        } else if (keyword == "element") {
            std::string name;
            long long count = -1;
            if (!(words >> name >> count) || count < 0) throw fail(n + 1, "expected 'element NAME COUNT'");
            if (name == "vertex") counts.vertices = count;
            if (name == "face") counts.faces = count;
            element = true;
        } else if (keyword == "property") {
            if (!element) throw fail(n + 1, "a property before any element");
            if (!plyProperty(words)) throw fail(n + 1, "expected 'property TYPE NAME' or 'property list TYPE TYPE NAME' (TYPE: " +
                                                         join(plyTypes(), ", ") + ")");
        } else if (keyword == "end_header") {
            ended = true;
        } else if (keyword != "comment" && keyword != "obj_info" && !keyword.empty()) {
            throw fail(n + 1, "unknown header line '" + line.substr(0, 40) + "'");
        }
    }
    if (!format || !ended) throw fail(n, "the header needs a 'format' line and ends with 'end_header'");
    // OpenMesh's ASCII reader loops, pushing vertex handles without bound, on a word that is
    // not a number (found by fuzzing): every word of an ASCII body must be one.
    for (++n; ascii && std::getline(in, line); ++n) {
        std::istringstream words(line);
        for (std::string word; words >> word;) {
            char* end = nullptr;
            std::strtod(word.c_str(), &end);
            if (end != word.c_str() + word.size())
                throw fail(n, "'" + word.substr(0, 20) + "' is not a number (an ASCII PLY body holds numbers only)");
        }
    }
    return counts;
}

// A binary STL's vertices, read before OpenMesh: it merges vertices by position, and a NaN
// (never equal to itself) makes its faces degenerate and silently dropped.
void checkBinaryStl(std::ifstream& in, const fs::path& path, long long bytes)
{
    char head[84];
    if (!in.read(head, 84) || std::string_view(head, 5) == "solid") return;  // ASCII STL: OpenMesh parses it
    std::uint32_t facets = 0;
    std::memcpy(&facets, head + 80, 4);
    if (84 + 50LL * facets != bytes) return;  // not binary after all; OpenMesh decides
    char facet[50];
    for (std::uint32_t f = 0; f < facets && in.read(facet, 50); ++f)
        for (int k = 0; k < 9; ++k) {
            float v;
            std::memcpy(&v, facet + 12 + 4 * k, 4);
            if (!std::isfinite(v))
                throw IoError(quoted(path) + ": facet " + std::to_string(f + 1) + " has a vertex coordinate that is not a finite number");
        }
}

// One vertex of an OBJ face: V, V/T, V//N or V/T/N, each an integer (negative counts back).
bool objFaceVertex(std::string_view token)
{
    auto integer = [](std::string_view s) {
        if (!s.empty() && s[0] == '-') s.remove_prefix(1);
        return !s.empty() && s.size() < 12 && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
    };
    const std::vector<std::string> parts = split(std::string(token), '/');
    if (parts.empty() || parts.size() > 3 || !integer(parts[0])) return false;
    for (size_t k = 1; k < parts.size(); ++k)
        if (!parts[k].empty() && !integer(parts[k])) return false;
    return true;
}

// An OBJ's face lines, checked before OpenMesh: it asserts (aborts) on a face none of whose
// vertices it can parse. A face is "f" and three or more vertices.
void checkObjFaces(std::istream& in, const fs::path& path)
{
    std::string line;
    for (long long n = 1; std::getline(in, line); ++n) {
        std::istringstream words(line);
        std::string keyword, token;
        if (!(words >> keyword) || keyword != "f") continue;
        int count = 0;
        for (; words >> token; ++count)
            if (!objFaceVertex(token))
                throw IoError(quoted(path) + ":" + std::to_string(n) + ": a face vertex must be V, V/T, V//N or V/T/N (integers), got '" +
                              token.substr(0, 20) + "'");
        if (count < 3) throw IoError(quoted(path) + ":" + std::to_string(n) + ": a face needs three or more vertices");
    }
}

// 3D Slicer's coordinate tag, "SPACE=RAS" or "SPACE=LPS", where each format has room for a
// comment: a binary STL's 80-byte header, an ASCII STL's "solid" line, a PLY header's comment
// lines, an OBJ's leading '#' lines. Files without one are LPS, as Slicer assumes since 4.11.
bool declaresRas(const fs::path& path, const std::string& ext)
{
    std::ifstream in(path, std::ios::binary);
    std::string head(4096, '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(in.gcount()));
    std::string comments;
    if (ext == ".stl") comments = head.rfind("solid", 0) == 0 ? head.substr(0, head.find('\n')) : head.substr(0, 80);
    std::istringstream lines(head);
    for (std::string line; (ext == ".ply" || ext == ".obj") && std::getline(lines, line);) {
        if (ext == ".ply" && line.rfind("end_header", 0) == 0) break;
        if (ext == ".obj" && !line.empty() && line[0] != '#') break;
        if ((ext == ".ply" && line.rfind("comment", 0) == 0) || ext == ".obj") comments += line + "\n";
    }
    return comments.find("SPACE=RAS") != std::string::npos;
}

DeclaredCounts declaredCounts(const fs::path& path, const std::string& ext)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) throw IoError(quoted(path) + ": cannot open");
    std::error_code ec;
    const auto bytes = static_cast<long long>(fs::file_size(path, ec));
    if (ext == ".stl") checkBinaryStl(in, path, bytes);
    if (ext == ".obj") checkObjFaces(in, path);
    DeclaredCounts counts = ext == ".ply" ? plyCounts(in, path) : DeclaredCounts{};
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

}  // namespace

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
    if (declaresRas(path, ext)) rasToLps(m);
    return m;
}

namespace {

// Slicer's tag in the 80-byte header (OpenMesh writes a fixed text there): MGR writes LPS.
void tagBinaryStl(const fs::path& file)
{
    std::string header = "SPACE=LPS (millimetres), written by MGR";
    header.resize(80, ' ');
    std::fstream out(file, std::ios::binary | std::ios::in | std::ios::out);
    out.write(header.data(), 80);
    if (!out) throw IoError(quoted(file) + ": cannot write the STL header");
}

}  // namespace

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
    // STL carries face normals only (OpenMesh computes them); PLY and OBJ take the vertices'.
    const bool stl = meshExtension(path) == ".stl";
    OpenMesh::IO::Options options = stl ? OpenMesh::IO::Options::Default : OpenMesh::IO::Options::VertexNormal;
    if (encoding == MeshEncoding::Binary) options += OpenMesh::IO::Options::Binary;
    if (stl) {
        om.request_face_normals();
        om.update_face_normals();
    }
    writeThroughTemporary(path, [&](const fs::path& temp) {
        // 9 significant digits: a float survives the ASCII round trip exactly.
        if (!OpenMesh::IO::write_mesh(om, temp.string(), options, 9))
            throw IoError(quoted(path) + ": cannot write" + messages.summary());
        if (stl && encoding == MeshEncoding::Binary) tagBinaryStl(temp);
    });
}

}  // namespace mgr::mesh_io
