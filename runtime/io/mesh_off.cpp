// OFF, read by MGR: the format is a few lines of numbers, and OpenMesh's reader loops, asserts
// or reserves without bound on malformed ones (found by fuzzing). ASCII [ST][C][N]OFF in 3D:
// the keyword, then "VERTICES FACES EDGES" on a line of its own, a line per vertex
// (x y z, normals after it for NOFF, the rest ignored), and a line per face ("n i1 ... in",
// 0-based, a colour after it ignored). '#' starts a comment. Binary OFF, 4OFF and nOFF are
// refused by name.
#include <charconv>
#include <fstream>

#include "runtime/base/text.h"
#include "runtime/engine/scene_error.h"
#include "runtime/io/mesh_formats.h"

namespace mgr::mesh_io {

namespace fs = std::filesystem;

namespace {

// The file's lines without comments and blank lines, each with its line number.
class OffLines {
public:
    OffLines(std::istream& in, const fs::path& path) : in_(in), path_(path) {}

    // The next line's words; throws when the file ends first.
    std::vector<std::string_view> next(const char* wanted)
    {
        while (std::getline(in_, line_)) {
            ++number_;
            line_ = line_.substr(0, line_.find('#'));
            words_ = words(line_);
            if (!words_.empty()) return words_;
        }
        throw IoError(quoted(path_) + ": ends before " + wanted + " (truncated)");
    }
    IoError error(const std::string& what) const { return IoError(quoted(path_) + ":" + std::to_string(number_) + ": " + what); }

private:
    static std::vector<std::string_view> words(const std::string& line)
    {
        std::vector<std::string_view> out;
        const std::string_view s = line;
        for (size_t at = s.find_first_not_of(" \t\r"); at != std::string_view::npos; at = s.find_first_not_of(" \t\r", at)) {
            const size_t end = std::min(s.find_first_of(" \t\r", at), s.size());
            out.push_back(s.substr(at, end - at));
            at = end;
        }
        return out;
    }
    std::istream& in_;
    fs::path path_;
    std::string line_;
    std::vector<std::string_view> words_;
    long long number_ = 0;
};

template <typename T>
bool parse(std::string_view word, T& value)
{
    const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
    return ec == std::errc() && end == word.data() + word.size();
}

struct OffHeader {
    bool normals = false;
    long long vertices = 0;
    long long faces = 0;
};

OffHeader readHeader(OffLines& lines)
{
    const auto first = lines.next("the OFF keyword");
    const std::string keyword(first[0]);
    std::string_view rest = keyword;
    OffHeader header;
    for (const char* prefix : {"ST", "C", "N", "4", "n"}) {
        if (rest.rfind(prefix, 0) != 0) continue;
        rest.remove_prefix(std::string_view(prefix).size());
        if (std::string_view(prefix) == "N") header.normals = true;
        if (std::string_view(prefix) == "4" || std::string_view(prefix) == "n")
            throw lines.error("'" + keyword + "' has more than 3 dimensions; MGR reads 3D OFF");
    }
    if (rest != "OFF") throw lines.error("expected the OFF keyword (OFF, COFF, NOFF, STOFF, ...), got '" + keyword.substr(0, 20) + "'");
    if (first.size() > 1 && first[1] == "BINARY") throw lines.error("binary OFF is not read; write it as ASCII OFF, PLY or glTF");
    if (first.size() > 1) throw lines.error("the counts 'VERTICES FACES EDGES' go on their own line after '" + keyword + "'");
    const auto counts = lines.next("the 'VERTICES FACES EDGES' line");
    if (counts.size() < 2 || !parse(counts[0], header.vertices) || !parse(counts[1], header.faces) || header.vertices < 0 ||
        header.faces < 0)
        throw lines.error("expected 'VERTICES FACES EDGES' (counts), got '" + std::string(counts[0]).substr(0, 40) + "'");
    return header;
}

glm::vec3 readVector(OffLines& lines, const std::vector<std::string_view>& words, size_t first)
{
    glm::vec3 v;
    for (int k = 0; k < 3; ++k)
        if (first + k >= words.size() || !parse(words[first + k], v[k]))
            throw lines.error("expected three numbers, got '" + std::string(first + k < words.size() ? words[first + k] : "") + "'");
    return v;
}

}  // namespace

Mesh readOff(const fs::path& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) throw IoError(quoted(path) + ": cannot open");
    OffLines lines(in, path);
    const OffHeader header = readHeader(lines);
    std::error_code ec;
    const auto bytes = static_cast<long long>(fs::file_size(path, ec));
    if (header.vertices + header.faces > bytes)  // every vertex and face takes a line
        throw IoError(quoted(path) + ": the header declares " + std::to_string(header.vertices) + " vertices and " +
                      std::to_string(header.faces) + " faces, more than a " + std::to_string(bytes) +
                      "-byte file can hold (truncated or corrupt)");
    Mesh m;
    m.positions.reserve(static_cast<size_t>(header.vertices));
    for (long long i = 0; i < header.vertices; ++i) {
        const auto words = lines.next("all its vertices");
        m.positions.push_back(readVector(lines, words, 0));
        if (header.normals) m.normals.push_back(readVector(lines, words, 3));
    }
    std::vector<std::uint32_t> polygon;
    for (long long f = 0; f < header.faces; ++f) {
        const auto words = lines.next("all its faces");
        long long n = 0;
        if (!parse(words[0], n) || n < 3 || static_cast<size_t>(n) + 1 > words.size())
            throw lines.error("expected a face 'N i1 ... iN' with N of 3 or more and N indices");
        polygon.clear();
        for (long long k = 1; k <= n; ++k) {
            long long index = -1;
            if (!parse(words[static_cast<size_t>(k)], index) || index < 0 || index >= header.vertices)
                throw lines.error("a face refers to a vertex that does not exist ('" + std::string(words[static_cast<size_t>(k)]) +
                                  "'; the file has " + std::to_string(header.vertices) + ")");
            polygon.push_back(static_cast<std::uint32_t>(index));
        }
        addFan(polygon, m.triangles);
    }
    if (m.triangles.empty()) throw IoError(quoted(path) + ": no triangles");
    fillMissingNormals(m);
    return m;
}

}  // namespace mgr::mesh_io
