// BYU tile geometry as the seed's mgrView read it, with its sidecar files (seed L7278-7409).
#include "runtime/io/mesh_formats.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <string_view>

#include "runtime/engine/scene_error.h"
#include "runtime/base/paths.h"

namespace mgr::mesh_io {

namespace fs = std::filesystem;

// BYU (Burkardt's description, https://people.sc.fsu.edu/~burkardt/data/byu/byu.html):
//   parts vertices polygons edges          (line 1; anything after the fourth number is ignored)
//   first last                             (one polygon range per part)
//   x y z ...                              (vertices, often two per line in E12.5 fields that touch:
//                                           "1.00000E+00-1.00000E+00")
//   i j k -l ...                           (1-based, the last index of each polygon negated)
// Everything after the polygon list (movie.byu's scalars and displacements) is ignored.

namespace {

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

}  // namespace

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

}  // namespace mgr::mesh_io
