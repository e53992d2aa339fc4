// VTK polydata, as 3D Slicer, ParaView and VTK write surfaces (docs/meshes.md, "VTK").
//
// Legacy .vtk is read by MGR: ITK 5.2's VTKPolyDataMeshIO miscounts VTK 9's version 5.1 cells
// (OFFSETS/CONNECTIVITY) and drops triangle strips without a word, and VTK itself is not a
// practical dependency (Debian's libvtk9-dev brings 118 packages: a JDK, MPI, GDAL). ASCII and
// BINARY (big-endian), versions 1.0 to 5.1, DATASET POLYDATA: POINTS, POLYGONS and
// TRIANGLE_STRIPS become triangles, VERTICES and LINES are skipped, POINT_DATA NORMALS are the
// normals, every other attribute and METADATA block is skipped by its declared size.
//
// XML .vtp is parsed by expat; arrays are ascii, base64 ("binary") or appended (raw or base64),
// plain or compressed by zlib (VTK's default compressor), with 32- or 64-bit headers, either
// byte order, one piece or several. Slicer's SPACE=RAS tag in the header (the title line, an XML
// comment) flips x and y as for STL; the default is LPS, as Slicer writes since 4.11.
#include <expat.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <map>

#include "runtime/base/limits.h"
#include "runtime/base/text.h"
#include "runtime/engine/scene_error.h"
#include "runtime/io/mesh_formats.h"

namespace mgr::mesh_io {

namespace fs = std::filesystem;

namespace {

// ---- shared ---------------------------------------------------------------------------------

std::string lower(std::string_view s)
{
    std::string out(s);
    std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return out;
}

// One value of `size` bytes at `p` (1 to 8): an IEEE float of 4 or 8 bytes, or an integer,
// signed or not; either byte order.
double decodeValue(const char* p, std::size_t size, bool real, bool isSigned, bool bigEndian)
{
    std::uint64_t bits = 0;
    for (std::size_t k = 0; k < size; ++k)
        bits |= std::uint64_t(static_cast<unsigned char>(p[bigEndian ? size - 1 - k : k])) << (8 * k);
    if (real && size == 4) {
        float f;
        const auto u = static_cast<std::uint32_t>(bits);
        std::memcpy(&f, &u, 4);
        return f;
    }
    if (real) {
        double d;
        std::memcpy(&d, &bits, 8);
        return d;
    }
    if (isSigned && size < 8 && (bits >> (8 * size - 1)) != 0) bits |= ~std::uint64_t(0) << (8 * size);  // sign-extend
    return isSigned ? static_cast<double>(static_cast<std::int64_t>(bits)) : static_cast<double>(bits);
}

// The cells of one kind: the vertex indices of each, flat, and where each ends.
struct Cells {
    std::vector<double> connectivity;
    std::vector<double> ends;  // ends[i]: one past cell i's last index in connectivity
};

// Polygons are fanned, strips unrolled with every other triangle turned so all keep the strip's
// winding. Indices are checked against the point count (plus `base`, for the pieces of a .vtp).
void addCells(const Cells& cells, bool strips, std::size_t base, std::size_t points, Mesh& m,
              const std::function<IoError(const std::string&)>& error)
{
    std::vector<std::uint32_t> cell;
    double start = 0;
    for (double end : cells.ends) {
        if (!(end >= start) || end > static_cast<double>(cells.connectivity.size()))
            throw error("a cell's offsets run backwards or past its connectivity (corrupt)");
        cell.clear();
        for (auto k = static_cast<std::size_t>(start); k < static_cast<std::size_t>(end); ++k) {
            const double index = cells.connectivity[k];
            if (!(index >= 0) || index >= static_cast<double>(points) || index != std::floor(index))
                throw error("a cell refers to point " + formatNumber(index) + "; there are " + std::to_string(points));
            cell.push_back(static_cast<std::uint32_t>(base + static_cast<std::size_t>(index)));
        }
        start = end;
        if (!strips) {
            addFan(cell, m.triangles);
            continue;
        }
        for (std::size_t k = 0; k + 2 < cell.size(); ++k) {
            const glm::uvec3 t = k % 2 == 0 ? glm::uvec3{cell[k], cell[k + 1], cell[k + 2]}
                                            : glm::uvec3{cell[k + 1], cell[k], cell[k + 2]};
            if (t.x != t.y && t.y != t.z && t.x != t.z) m.triangles.push_back(t);
        }
    }
}

Mesh finish(Mesh m, const fs::path& path, bool ras, const std::string& skipped)
{
    if (m.triangles.empty())
        throw IoError(quoted(path) + ": no polygons or triangle strips" + (skipped.empty() ? "" : " (it has " + skipped + ")") +
                      "; MGR draws surfaces");
    fillMissingNormals(m);
    if (ras) rasToLps(m);
    return m;
}

// ---- legacy .vtk ----------------------------------------------------------------------------

// Bytes per value of a legacy type name; 0 for one MGR does not read.
std::size_t legacySize(const std::string& type)
{
    static const std::map<std::string, std::size_t> kSizes{
        {"unsigned_char", 1}, {"char", 1}, {"unsigned_short", 2}, {"short", 2}, {"unsigned_int", 4}, {"int", 4},
        {"unsigned_long", 8}, {"long", 8}, {"float", 4}, {"double", 8}, {"vtktypeint64", 8}, {"vtktypeuint64", 8},
        {"vtkidtype", 8}};
    const auto it = kSizes.find(lower(type));
    return it == kSizes.end() ? 0 : it->second;
}

class LegacyFile {
public:
    LegacyFile(const fs::path& path) : path_(path), bytes_(readFile(path)) {}

    // The next non-blank line's words; empty at the end of the file.
    std::vector<std::string> line()
    {
        while (at_ < bytes_.size()) {
            const std::size_t end = std::min(bytes_.find('\n', at_), bytes_.size());
            lineStart_ = at_;
            const std::string text = bytes_.substr(at_, end - at_);
            at_ = std::min(end + 1, bytes_.size());
            auto out = words(text);
            if (!out.empty()) return out;
        }
        lineStart_ = bytes_.size();
        return {};
    }
    // The next line as it is (the title).
    std::string rawLine()
    {
        const std::size_t end = std::min(bytes_.find('\n', at_), bytes_.size());
        std::string text = bytes_.substr(at_, end - at_);
        at_ = std::min(end + 1, bytes_.size());
        return text;
    }
    // `count` values of `type`: text numbers, or big-endian binary right after the header line.
    std::vector<double> values(const std::string& type, long long count, bool binary) { return read(type, count, binary, true); }
    // The same, passed over: nothing is decoded or kept.
    void skip(const std::string& type, long long count, bool binary) { (void)read(type, count, binary, false); }
    std::vector<double> read(const std::string& type, long long count, bool binary, bool keep)
    {
        const std::size_t size = legacySize(type);
        if (size == 0) throw error("data of type '" + type.substr(0, 40) + "' is not read (numbers only)");
        const std::size_t left = bytes_.size() - std::min(at_, bytes_.size());
        if (count < 0 || static_cast<unsigned long long>(count) > left / (binary ? size : 1))
            throw error("declares " + std::to_string(count) + " values, more than the " + std::to_string(left) +
                        " bytes left in the file (truncated or corrupt)");
        if (!keep && binary) {
            at_ += static_cast<std::size_t>(count) * size;
            return {};
        }
        if (!keep) {
            for (long long k = 0; k < count; ++k) nextWord();
            return {};
        }
        std::vector<double> out(static_cast<std::size_t>(count));
        binary ? readBinary(type, size, out) : readText(out);
        return out;
    }
    // Lines up to the next blank one (a METADATA block).
    void skipBlock()
    {
        while (at_ < bytes_.size()) {
            const std::size_t end = std::min(bytes_.find('\n', at_), bytes_.size());
            const bool blank = words(bytes_.substr(at_, end - at_)).empty();
            at_ = std::min(end + 1, bytes_.size());
            if (blank) return;
        }
    }

    IoError error(const std::string& what) const
    {
        const auto line = 1 + std::count(bytes_.begin(), bytes_.begin() + static_cast<long>(std::min(lineStart_, bytes_.size())), '\n');
        return IoError(quoted(path_) + ":" + std::to_string(line) + ": " + what);
    }

private:
    static std::vector<std::string> words(const std::string& text)
    {
        std::vector<std::string> out;
        std::size_t at = 0;
        while ((at = text.find_first_not_of(" \t\r\f\v", at)) != std::string::npos) {
            const std::size_t end = std::min(text.find_first_of(" \t\r\f\v", at), text.size());
            out.push_back(text.substr(at, end - at));
            at = end;
        }
        return out;
    }
    // The next whitespace-separated word of the data; throws at the end of the file.
    std::string_view nextWord()
    {
        while (at_ < bytes_.size() && std::isspace(static_cast<unsigned char>(bytes_[at_]))) ++at_;
        if (at_ >= bytes_.size()) throw error("ends before all its values (truncated)");
        const auto end = std::find_if(bytes_.begin() + static_cast<long>(at_), bytes_.end(),
                                      [](char c) { return std::isspace(static_cast<unsigned char>(c)); });
        const std::string_view word(bytes_.data() + at_, static_cast<std::size_t>(end - bytes_.begin()) - at_);
        at_ += word.size();
        return word;
    }
    void readText(std::vector<double>& out)
    {
        for (double& v : out) {
            const std::string_view word = nextWord();
            const auto parsed = std::from_chars(word.data(), word.data() + word.size(), v);
            if (parsed.ec != std::errc() || parsed.ptr != word.data() + word.size())
                throw error("expected a number, got '" + std::string(word.substr(0, 40)) + "'");
        }
    }
    void readBinary(const std::string& type, std::size_t size, std::vector<double>& out)
    {
        const std::string t = lower(type);
        const bool real = t == "float" || t == "double";
        const bool isSigned = t == "char" || t == "short" || t == "int" || t == "long" || t == "vtktypeint64" || t == "vtkidtype";
        for (double& v : out) {
            v = decodeValue(bytes_.data() + at_, size, real, isSigned, true);  // legacy binary is big-endian
            at_ += size;
        }
    }

    fs::path path_;
    std::string bytes_;
    std::size_t at_ = 0;
    std::size_t lineStart_ = 0;
};

long long count(LegacyFile& file, const std::vector<std::string>& words, std::size_t k, const char* what)
{
    long long n = -1;
    if (k >= words.size() || std::from_chars(words[k].data(), words[k].data() + words[k].size(), n).ec != std::errc() || n < 0)
        throw file.error("expected " + std::string(what) + " after '" + words[0] + "'");
    return n;
}

std::string word(const std::vector<std::string>& words, std::size_t k) { return k < words.size() ? words[k] : ""; }

// Legacy cells: "KEY n size" then, before 5.0, `size` integers "k i1 .. ik" per cell; from 5.0,
// OFFSETS (n values, the first 0) and CONNECTIVITY (size values) arrays.
Cells readLegacyCells(LegacyFile& file, const std::vector<std::string>& header, bool binary, bool offsets)
{
    const long long n = count(file, header, 1, "a cell count");
    const long long size = count(file, header, 2, "a size");
    Cells cells;
    if (offsets) {
        for (const char* key : {"OFFSETS", "CONNECTIVITY"}) {
            const auto words = file.line();
            if (word(words, 0) != key) throw file.error("expected " + std::string(key) + " after '" + header[0] + "'");
            auto values = file.values(word(words, 1), key == std::string("OFFSETS") ? n : size, binary);
            if (key == std::string("OFFSETS")) {
                if (!values.empty() && values[0] != 0) throw file.error("OFFSETS must start at 0");
                cells.ends.assign(values.begin() + (values.empty() ? 0 : 1), values.end());
            } else {
                cells.connectivity = std::move(values);
            }
        }
        return cells;
    }
    const auto flat = file.values("int", size, binary);
    for (std::size_t at = 0; static_cast<long long>(cells.ends.size()) < n; ) {
        if (at >= flat.size()) throw file.error("declares " + std::to_string(n) + " cells in " + std::to_string(size) + " numbers, which hold fewer");
        const double k = flat[at];
        if (!(k >= 0) || k > static_cast<double>(flat.size() - at - 1)) throw file.error("a cell's size runs past the section");
        for (std::size_t i = 1; i <= static_cast<std::size_t>(k); ++i) cells.connectivity.push_back(flat[at + i]);
        cells.ends.push_back(static_cast<double>(cells.connectivity.size()));
        at += static_cast<std::size_t>(k) + 1;
    }
    return cells;
}

// One attribute of POINT_DATA or CELL_DATA with `n` tuples; returns the values of NORMALS.
std::vector<double> readAttribute(LegacyFile& file, const std::vector<std::string>& words, long long n, bool binary)
{
    const std::string& key = words[0];
    const auto times = [&](long long k) {
        if (n > 0 && k > std::numeric_limits<long long>::max() / n) throw file.error("declares more values than a file can hold");
        return n * k;
    };
    if (key == "NORMALS") return file.values(word(words, 2), times(3), binary);
    if (key == "VECTORS") file.skip(word(words, 2), times(3), binary);
    else if (key == "TENSORS") file.skip(word(words, 2), times(9), binary);
    else if (key == "TENSORS6") file.skip(word(words, 2), times(6), binary);
    else if (key == "GLOBAL_IDS" || key == "PEDIGREE_IDS") file.skip(word(words, 2), n, binary);
    else if (key == "TEXTURE_COORDINATES") file.skip(word(words, 3), times(count(file, words, 2, "a dimension")), binary);
    else if (key == "COLOR_SCALARS") file.skip(binary ? "unsigned_char" : "float", times(count(file, words, 2, "a component count")), binary);
    else if (key == "LOOKUP_TABLE") file.skip(binary ? "unsigned_char" : "float", 4 * count(file, words, 2, "a size"), binary);
    else if (key == "SCALARS") {
        const long long components = words.size() > 3 ? count(file, words, 3, "a component count") : 1;
        auto next = file.line();
        if (word(next, 0) != "LOOKUP_TABLE") throw file.error("expected LOOKUP_TABLE after SCALARS");
        file.skip(word(words, 2), times(components), binary);
    } else if (key == "FIELD") {
        const long long arrays = count(file, words, 2, "an array count");
        for (long long a = 0; a < arrays; ++a) {
            auto array = file.line();
            if (word(array, 0) == "METADATA") {
                file.skipBlock();
                array = file.line();
            }
            const long long components = count(file, array, 1, "a component count");
            const long long tuples = count(file, array, 2, "a tuple count");
            if (tuples > 0 && components > std::numeric_limits<long long>::max() / tuples) throw file.error("declares too many values");
            file.skip(word(array, 3), components * tuples, binary);
        }
    } else {
        throw file.error("unknown section '" + key.substr(0, 40) + "'");
    }
    return {};
}

}  // namespace

Mesh readVtkLegacy(const fs::path& path)
{
    LegacyFile file(path);
    const auto first = file.line();
    if (word(first, 0) != "#" || lower(word(first, 1)) != "vtk" || word(first, 2) != "DataFile")
        throw file.error("not a VTK file: the first line must be '# vtk DataFile Version X.Y'");
    const std::string version = word(first, 4);
    const bool offsets = !version.empty() && version[0] >= '5';
    const bool ras = file.rawLine().find("SPACE=RAS") != std::string::npos;
    const std::string encoding = word(file.line(), 0);
    if (encoding != "ASCII" && encoding != "BINARY") throw file.error("expected ASCII or BINARY, got '" + encoding.substr(0, 40) + "'");
    const bool binary = encoding == "BINARY";
    const auto dataset = file.line();
    if (word(dataset, 0) != "DATASET") throw file.error("expected 'DATASET POLYDATA'");
    if (word(dataset, 1) != "POLYDATA")
        throw file.error("is a VTK " + word(dataset, 1).substr(0, 40) + " dataset; MGR reads POLYDATA (surfaces)");

    Mesh m;
    std::vector<std::pair<Cells, bool>> cells;  // with "is a strip"
    long long points = -1, skippedCells = 0;
    long long tuples = -1;
    bool pointData = false;
    for (auto words = file.line(); !words.empty(); words = file.line()) {
        const std::string& key = words[0];
        if (key == "POINTS") {
            if (points >= 0) throw file.error("a second POINTS section");
            points = count(file, words, 1, "a point count");
            if (points > std::numeric_limits<long long>::max() / 3) throw file.error("declares too many points");
            const auto xyz = file.values(word(words, 2), 3 * points, binary);
            m.positions.resize(static_cast<std::size_t>(points));
            for (std::size_t i = 0; i < m.positions.size(); ++i)
                m.positions[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
        } else if (key == "POLYGONS" || key == "TRIANGLE_STRIPS") {
            cells.emplace_back(readLegacyCells(file, words, binary, offsets), key == "TRIANGLE_STRIPS");
        } else if (key == "VERTICES" || key == "LINES") {
            skippedCells += static_cast<long long>(readLegacyCells(file, words, binary, offsets).ends.size());
        } else if (key == "POINT_DATA" || key == "CELL_DATA") {
            tuples = count(file, words, 1, "a count");
            pointData = key == "POINT_DATA";
        } else if (key == "METADATA") {
            file.skipBlock();
        } else if (key == "FIELD" && tuples < 0) {
            readAttribute(file, words, 0, binary);  // the dataset's field data, before any points
        } else {
            if (tuples < 0) throw file.error("unknown section '" + key.substr(0, 40) + "'");
            auto normals = readAttribute(file, words, tuples, binary);
            if (pointData && !normals.empty() && tuples == points) {
                m.normals.resize(static_cast<std::size_t>(points));
                for (std::size_t i = 0; i < m.normals.size(); ++i)
                    m.normals[i] = {normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]};
            }
        }
    }
    if (points < 0) throw file.error("has no POINTS section");
    const auto error = [&](const std::string& what) { return IoError(quoted(path) + ": " + what); };
    for (const auto& [c, strips] : cells) addCells(c, strips, 0, m.positions.size(), m, error);
    return finish(std::move(m), path, ras, skippedCells > 0 ? std::to_string(skippedCells) + " vertices or lines" : "");
}

// ---- XML .vtp -------------------------------------------------------------------------------

namespace {

struct XmlArray {
    std::string section;  // the element it is in: Points, Polys, Strips, PointData, ...
    std::map<std::string, std::string> attributes;
    std::string text;
    long line = 0;
};

struct XmlPiece {
    long long points = -1;
    long long skipped = 0;  // NumberOfVerts + NumberOfLines: cells that are not surfaces
    std::vector<XmlArray> arrays;
    std::string normals;  // PointData's Normals attribute: the normals array's name
};

struct XmlDocument {
    std::map<std::string, std::string> file;  // VTKFile's attributes
    std::vector<XmlPiece> pieces;
    std::vector<std::string> stack;
    bool sawPolyData = false;
    std::string appendedEncoding;
    XML_Parser parser = nullptr;
    bool inArray() const { return !stack.empty() && stack.back() == "DataArray" && !pieces.empty() && !pieces.back().arrays.empty(); }
};

std::map<std::string, std::string> attributesOf(const XML_Char** attributes)
{
    std::map<std::string, std::string> out;
    for (int k = 0; attributes[k] && attributes[k + 1]; k += 2) out[attributes[k]] = attributes[k + 1];
    return out;
}

void XMLCALL startElement(void* user, const XML_Char* name, const XML_Char** attributes)
{
    auto& doc = *static_cast<XmlDocument*>(user);
    const std::string element = name;
    const auto attrs = attributesOf(attributes);
    if (element == "VTKFile") doc.file = attrs;
    if (element == "PolyData") doc.sawPolyData = true;
    if (element == "AppendedData") doc.appendedEncoding = attrs.count("encoding") ? attrs.at("encoding") : "raw";
    if (element == "Piece") {
        XmlPiece piece;
        const auto number = [&](const char* key, long long& value) {
            const auto it = attrs.find(key);
            if (it != attrs.end()) std::from_chars(it->second.data(), it->second.data() + it->second.size(), value);
        };
        number("NumberOfPoints", piece.points);
        long long verts = 0, lines = 0;
        number("NumberOfVerts", verts);
        number("NumberOfLines", lines);
        piece.skipped = std::max(verts, 0LL) + std::max(lines, 0LL);
        doc.pieces.push_back(piece);
    }
    if (element == "PointData" && !doc.pieces.empty() && attrs.count("Normals")) doc.pieces.back().normals = attrs.at("Normals");
    if (element == "DataArray" && !doc.pieces.empty() && !doc.stack.empty()) {
        doc.pieces.back().arrays.push_back({doc.stack.back(), attrs, "", static_cast<long>(XML_GetCurrentLineNumber(doc.parser))});
    }
    doc.stack.push_back(element);
}

void XMLCALL endElement(void* user, const XML_Char*)
{
    auto& doc = *static_cast<XmlDocument*>(user);
    if (!doc.stack.empty()) doc.stack.pop_back();
}

void XMLCALL characters(void* user, const XML_Char* text, int length)
{
    auto& doc = *static_cast<XmlDocument*>(user);
    if (doc.inArray()) doc.pieces.back().arrays.back().text.append(text, static_cast<std::size_t>(length));
}

// Base64 with its padding honoured mid-stream: VTK encodes an array's header and its data as
// two streams, one after the other. Whitespace is skipped; any other character is an error.
bool decodeBase64(std::string_view text, std::string& out)
{
    static const auto kTable = [] {
        std::array<int, 256> t{};
        t.fill(-1);
        const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        for (int i = 0; i < 64; ++i) t[static_cast<unsigned char>(digits[i])] = i;
        return t;
    }();
    int quad[4];
    int filled = 0, padding = 0;
    for (char c : text) {
        if (std::isspace(static_cast<unsigned char>(c))) continue;
        if (c == '=') {
            quad[filled++] = 0;
            ++padding;
        } else {
            const int v = kTable[static_cast<unsigned char>(c)];
            if (v < 0 || padding > 0) return false;
            quad[filled++] = v;
        }
        if (filled < 4) continue;
        const unsigned bits = (unsigned(quad[0]) << 18) | (unsigned(quad[1]) << 12) | (unsigned(quad[2]) << 6) | unsigned(quad[3]);
        const char bytes[3] = {char(bits >> 16), char(bits >> 8), char(bits)};
        if (padding > 2) return false;
        out.append(bytes, static_cast<std::size_t>(3 - padding));
        filled = padding = 0;
    }
    return filled == 0;
}

std::size_t xmlSize(const std::string& type)
{
    static const std::map<std::string, std::size_t> kSizes{{"Int8", 1}, {"UInt8", 1}, {"Int16", 2}, {"UInt16", 2},
                                                           {"Int32", 4}, {"UInt32", 4}, {"Int64", 8}, {"UInt64", 8},
                                                           {"Float32", 4}, {"Float64", 8}};
    const auto it = kSizes.find(type);
    return it == kSizes.end() ? 0 : it->second;
}

class VtpReader {
public:
    VtpReader(const fs::path& path) : path_(path) {}

    Mesh read()
    {
        std::string bytes = readFile(path_);
        const bool ras = bytes.substr(0, 4096).find("SPACE=RAS") != std::string::npos;
        cutAppended(bytes);
        parse(bytes);
        if (doc_.file.count("type") && doc_.file.at("type") != "PolyData")
            throw error("is a VTK " + doc_.file.at("type").substr(0, 40) + " file; MGR reads PolyData (.vtp surfaces)");
        if (!doc_.sawPolyData || doc_.pieces.empty()) throw error("has no PolyData piece");
        const std::string order = attribute(doc_.file, "byte_order", "LittleEndian");
        if (order != "LittleEndian" && order != "BigEndian") throw error("unknown byte_order '" + order.substr(0, 40) + "'");
        bigEndian_ = order == "BigEndian";
        header64_ = attribute(doc_.file, "header_type", "UInt32") == "UInt64";
        compressor_ = attribute(doc_.file, "compressor", "");
        if (!compressor_.empty() && compressor_ != "vtkZLibDataCompressor")
            throw error("is compressed by " + compressor_.substr(0, 40) +
                        "; MGR reads uncompressed and zlib-compressed files (VTK's default)");
        Mesh m;
        long long skipped = 0;
        for (const XmlPiece& piece : doc_.pieces) skipped += readPiece(piece, m);
        if (!m.normals.empty()) m.normals.resize(m.positions.size());  // zero: faces give them, in fillMissingNormals
        return finish(std::move(m), path_, ras, skipped > 0 ? std::to_string(skipped) + " vertices or lines" : "");
    }

private:
    IoError error(const std::string& what, long line = 0) const
    {
        return IoError(quoted(path_) + (line > 0 ? ":" + std::to_string(line) : "") + ": " + what);
    }
    static std::string attribute(const std::map<std::string, std::string>& a, const std::string& key, const std::string& fallback)
    {
        const auto it = a.find(key);
        return it == a.end() ? fallback : it->second;
    }

    // Appended data is raw bytes after '_', which no XML parser takes: it is kept aside and cut out.
    void cutAppended(std::string& bytes)
    {
        const std::size_t tag = bytes.find("<AppendedData");
        if (tag == std::string::npos) return;
        const std::size_t open = bytes.find('>', tag);
        const std::size_t mark = open == std::string::npos ? open : bytes.find('_', open);
        const std::size_t close = bytes.rfind("</AppendedData>");
        if (mark == std::string::npos || close == std::string::npos || close < mark)
            throw error("its AppendedData has no '_' or no end (truncated)");
        appended_ = bytes.substr(mark + 1, close - mark - 1);
        bytes.erase(mark, close - mark);
    }

    void parse(const std::string& text)
    {
        XML_Parser parser = XML_ParserCreate(nullptr);
        if (!parser) throw error("cannot start the XML parser");
        doc_.parser = parser;
        XML_SetUserData(parser, &doc_);
        XML_SetElementHandler(parser, startElement, endElement);
        XML_SetCharacterDataHandler(parser, characters);
        bool ok = true;
        for (std::size_t at = 0; ok && at < text.size(); at += 1 << 30) {
            const auto chunk = static_cast<int>(std::min<std::size_t>(text.size() - at, 1 << 30));
            ok = XML_Parse(parser, text.data() + at, chunk, at + static_cast<std::size_t>(chunk) >= text.size()) != XML_STATUS_ERROR;
        }
        if (text.empty()) ok = XML_Parse(parser, "", 0, 1) != XML_STATUS_ERROR;
        const long line = static_cast<long>(XML_GetCurrentLineNumber(parser));
        const std::string why = ok ? "" : XML_ErrorString(XML_GetErrorCode(parser));
        XML_ParserFree(parser);
        if (!ok) throw error("not well-formed XML (" + why + ")", line);
    }

    long long readPiece(const XmlPiece& piece, Mesh& m)
    {
        const std::size_t base = m.positions.size();
        const XmlArray* points = find(piece, "Points", "");
        if (!points) throw error("a piece has no Points array");
        const auto xyz = values(*points, 3);
        if (piece.points >= 0 && static_cast<long long>(xyz.size()) != 3 * piece.points)
            throw error("NumberOfPoints is " + std::to_string(piece.points) + ", its Points array holds " + std::to_string(xyz.size() / 3), points->line);
        for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) m.positions.push_back({xyz[i], xyz[i + 1], xyz[i + 2]});
        const std::size_t n = m.positions.size() - base;
        const auto cellError = [this](const std::string& what) { return error(what); };
        for (const char* section : {"Polys", "Strips"}) {
            const Cells c = cells(piece, section);
            addCells(c, section == std::string("Strips"), base, n, m, cellError);
        }
        const XmlArray* normals = piece.normals.empty() ? nullptr : find(piece, "PointData", piece.normals);
        if (normals) {
            const auto v = values(*normals, 3);
            if (v.size() == 3 * n) {
                m.normals.resize(base);
                for (std::size_t i = 0; i < v.size(); i += 3) m.normals.push_back({v[i], v[i + 1], v[i + 2]});
            }
        }
        return piece.skipped;
    }

    static const XmlArray* find(const XmlPiece& piece, const std::string& section, const std::string& name)
    {
        for (const XmlArray& a : piece.arrays)
            if (a.section == section && (name.empty() || attribute(a.attributes, "Name", "") == name)) return &a;
        return nullptr;
    }

    Cells cells(const XmlPiece& piece, const std::string& section)
    {
        Cells c;
        const XmlArray* connectivity = find(piece, section, "connectivity");
        const XmlArray* offsets = find(piece, section, "offsets");
        if (!connectivity && !offsets) return c;
        if (!connectivity || !offsets) throw error(section + " needs both a connectivity and an offsets array");
        c.connectivity = values(*connectivity, 1);
        c.ends = values(*offsets, 1);
        return c;
    }

    // An array's numbers, whatever its format; `components` is what MGR needs of it.
    std::vector<double> values(const XmlArray& a, std::size_t components)
    {
        const std::string type = attribute(a.attributes, "type", "");
        const std::size_t size = xmlSize(type);
        if (size == 0) throw error("a DataArray of type '" + type.substr(0, 40) + "' is not read (numbers only)", a.line);
        const std::string given = attribute(a.attributes, "NumberOfComponents", "1");
        if (given != std::to_string(components)) throw error("an array MGR reads with " + std::to_string(components) + " components has " + given.substr(0, 20), a.line);
        const std::string format = attribute(a.attributes, "format", "ascii");
        std::vector<double> out;
        if (format == "ascii") {
            std::string_view s = a.text;
            for (std::size_t at = s.find_first_not_of(" \t\r\n"); at != std::string_view::npos; at = s.find_first_not_of(" \t\r\n", at)) {
                const std::size_t end = std::min(s.find_first_of(" \t\r\n", at), s.size());
                double v = 0;
                const auto parsed = std::from_chars(s.data() + at, s.data() + end, v);
                if (parsed.ec != std::errc() || parsed.ptr != s.data() + end)
                    throw error("expected a number, got '" + std::string(s.substr(at, std::min<std::size_t>(end - at, 40))) + "'", a.line);
                out.push_back(v);
                at = end;
            }
        } else if (format == "binary") {
            std::string raw;
            if (!decodeBase64(a.text, raw)) throw error("a binary DataArray is not base64", a.line);
            numbers(unpack(raw, 0), type, size, out);
        } else if (format == "appended") {
            long long offset = -1;
            const std::string o = attribute(a.attributes, "offset", "");
            std::from_chars(o.data(), o.data() + o.size(), offset);
            if (offset < 0 || static_cast<std::size_t>(offset) > appended_.size()) throw error("an appended DataArray's offset is outside the AppendedData", a.line);
            std::string raw;
            if (doc_.appendedEncoding == "base64") {
                if (!decodeBase64(std::string_view(appended_).substr(static_cast<std::size_t>(offset)), raw)) throw error("the AppendedData is not base64");
            } else if (doc_.appendedEncoding == "raw") {
                raw = appended_.substr(static_cast<std::size_t>(offset));
            } else {
                throw error("unknown AppendedData encoding '" + doc_.appendedEncoding.substr(0, 40) + "'");
            }
            numbers(unpack(raw, 0), type, size, out);
        } else {
            throw error("unknown DataArray format '" + format.substr(0, 40) + "'", a.line);
        }
        if (out.size() % components != 0) throw error("an array's length is not a multiple of its components", a.line);
        return out;
    }

    std::uint64_t integer(const std::string& raw, std::size_t at) const
    {
        const std::size_t size = header64_ ? 8 : 4;
        if (at + size > raw.size()) throw error("a binary array's header is cut short (truncated)");
        std::uint64_t v = 0;
        for (std::size_t k = 0; k < size; ++k)
            v |= std::uint64_t(static_cast<unsigned char>(raw[at + (bigEndian_ ? size - 1 - k : k)])) << (8 * k);
        return v;
    }

    // The array's bytes from its header: [bytes][data], or compressed: [blocks][block size][last
    // block size][compressed sizes...][zlib blocks...].
    std::string unpack(const std::string& raw, std::size_t at) const
    {
        const std::size_t word = header64_ ? 8 : 4;
        if (compressor_.empty()) {
            const std::uint64_t n = integer(raw, at);
            if (n > raw.size() - at - word) throw error("a binary array declares " + std::to_string(n) + " bytes, more than the file holds (truncated)");
            return raw.substr(at + word, static_cast<std::size_t>(n));
        }
        const std::uint64_t blocks = integer(raw, at), blockSize = integer(raw, at + word), last = integer(raw, at + 2 * word);
        if (blocks > raw.size() / word || (blocks > 0 && blockSize > memoryBudget() / blocks) || last > blockSize)
            throw error("a compressed array declares " + std::to_string(blocks) + " blocks of " + std::to_string(blockSize) + " bytes, beyond the memory budget (corrupt)");
        std::string out;
        std::size_t data = at + (3 + static_cast<std::size_t>(blocks)) * word;
        for (std::uint64_t b = 0; b < blocks; ++b) {
            const std::uint64_t compressed = integer(raw, at + static_cast<std::size_t>(3 + b) * word);
            if (data > raw.size() || compressed > raw.size() - data) throw error("a compressed block runs past the file (truncated)");
            uLongf length = static_cast<uLongf>(b + 1 == blocks && last != 0 ? last : blockSize);
            std::string block(static_cast<std::size_t>(length), '\0');
            if (uncompress(reinterpret_cast<Bytef*>(block.data()), &length, reinterpret_cast<const Bytef*>(raw.data() + data),
                           static_cast<uLong>(compressed)) != Z_OK)
                throw error("a zlib block does not decompress (corrupt)");
            out.append(block, 0, length);
            data += static_cast<std::size_t>(compressed);
        }
        return out;
    }

    void numbers(const std::string& bytes, const std::string& type, std::size_t size, std::vector<double>& out) const
    {
        if (bytes.size() % size != 0) throw error("a binary array's length is not a whole number of " + type + " values");
        out.resize(bytes.size() / size);
        const bool real = type[0] == 'F';
        const bool isSigned = type[0] == 'I';
        for (std::size_t i = 0; i < out.size(); ++i) out[i] = decodeValue(bytes.data() + i * size, size, real, isSigned, bigEndian_);
    }

    fs::path path_;
    XmlDocument doc_;
    std::string appended_;
    bool bigEndian_ = false;
    bool header64_ = false;
    std::string compressor_;
};

}  // namespace

Mesh readVtp(const fs::path& path) { return VtpReader(path).read(); }

}  // namespace mgr::mesh_io
