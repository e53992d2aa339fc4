#include "runtime/io/nifti_header.h"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <vector>

#include "runtime/engine/scene_error.h"

namespace mgr {

namespace {

constexpr std::size_t kHeaderBytes = 348;

// Fields of the NIfTI-1 header (nifti1.h) by byte offset, in either byte order.
class Fields {
public:
    Fields(const unsigned char* bytes, bool swap) : bytes_(bytes), swap_(swap) {}
    template <class T> T get(std::size_t offset) const
    {
        unsigned char raw[sizeof(T)];
        std::memcpy(raw, bytes_ + offset, sizeof(T));
        if (swap_) std::reverse(raw, raw + sizeof(T));
        T v;
        std::memcpy(&v, raw, sizeof(T));
        return v;
    }
    float f(std::size_t offset) const { return get<float>(offset); }
    short s(std::size_t offset) const { return get<short>(offset); }

private:
    const unsigned char* bytes_;
    bool swap_;
};

// index -> world (RAS mm) as a 3 x 4 affine: columns i, j, k, then the offset.
struct Affine {
    glm::dmat3 linear{1.0};
    glm::dvec3 offset{0.0};
};

Affine sform(const Fields& h)
{
    Affine a;
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 4; ++col) {
            const double v = h.f(280 + static_cast<std::size_t>(16 * row + 4 * col));
            if (col < 3) a.linear[col][row] = v;
            else a.offset[row] = v;
        }
    return a;
}

// nifti1_io's quatern_to_mat44: the rotation from (b, c, d), then the voxel sizes, with qfac
// (pixdim[0], -1 or 1) on k.
Affine qform(const Fields& h, const glm::dvec3& pixdim)
{
    double b = h.f(256), c = h.f(260), d = h.f(264);
    double a = 1.0 - (b * b + c * c + d * d);
    if (a < 1e-7) {  // a 180-degree rotation: normalize (b, c, d), a = 0
        const double n = std::sqrt(b * b + c * c + d * d);
        if (n > 0) b /= n, c /= n, d /= n;
        a = 0.0;
    } else {
        a = std::sqrt(a);
    }
    const glm::dmat3 r(glm::dvec3(a * a + b * b - c * c - d * d, 2 * (b * c + a * d), 2 * (b * d - a * c)),
                       glm::dvec3(2 * (b * c - a * d), a * a + c * c - b * b - d * d, 2 * (c * d + a * b)),
                       glm::dvec3(2 * (b * d + a * c), 2 * (c * d - a * b), a * a + d * d - c * c - b * b));
    const double qfac = h.f(76) < 0 ? -1.0 : 1.0;
    Affine out;
    out.linear = glm::dmat3(r[0] * pixdim.x, r[1] * pixdim.y, r[2] * (pixdim.z * qfac));
    out.offset = {h.f(268), h.f(272), h.f(276)};
    return out;
}

// nibabel's base affine for a header with neither: Analyze's radiological x, the grid centred.
Affine analyzeDefault(const glm::dvec3& pixdim, const glm::ivec3& size)
{
    Affine out;
    out.linear = glm::dmat3(glm::dvec3(-pixdim.x, 0, 0), glm::dvec3(0, pixdim.y, 0), glm::dvec3(0, 0, pixdim.z));
    out.offset = {(size.x - 1) * pixdim.x / 2.0, -(size.y - 1) * pixdim.y / 2.0, -(size.z - 1) * pixdim.z / 2.0};
    return out;
}

// RAS -> LPS, then columns split into voxel sizes and unit directions (kept as the file has
// them, sheared or not: every MGR transform inverts the matrix).
Geometry geometryOf(const Affine& ras, const glm::ivec3& size)
{
    Geometry g;
    g.size = size;
    const glm::dmat3 flip(glm::dvec3(-1, 0, 0), glm::dvec3(0, -1, 0), glm::dvec3(0, 0, 1));
    const glm::dmat3 lps = flip * ras.linear;
    for (int col = 0; col < 3; ++col) {
        const double length = glm::length(lps[col]);
        if (!(length > 1e-9) || !std::isfinite(length)) throw IoError("maps index axis " + std::to_string(col) + " to no length");
        g.spacing[col] = length;
        g.direction[col] = lps[col] / length;
    }
    const double det = glm::determinant(g.direction);
    if (!(std::abs(det) > 1e-6)) throw IoError("maps the grid onto a plane (its axes are parallel)");
    g.origin = flip * ras.offset;
    return g;
}

std::string codeName(short code)
{
    switch (code) {
    case 1: return "scanner";
    case 2: return "aligned";
    case 3: return "Talairach";
    case 4: return "MNI";
    default: return "code " + std::to_string(code);
    }
}

// Whether a magic is one nifti1_io's NIFTI_VERSION takes for NIfTI: "n+D" or "niD" with D
// from 1 to 9, then a zero byte. It reads a 348-byte header with "n+2" as it reads "n+1".
bool niftiMagic(const unsigned char* m)
{
    return m[0] == 'n' && (m[1] == '+' || m[1] == 'i') && m[2] >= '1' && m[2] <= '9' && m[3] == 0;
}

// The header's fields in its own byte order; nothing for NIfTI-2 or another format. A NIfTI-1
// header is one whose sizeof_hdr is 348 or whose magic is NIfTI's (niftiMagic): ITK reads one
// with a wrong sizeof_hdr when the magic is right, and one whose magic says version 2 (both
// found by fuzzing). The byte order is the one that makes dim[0] 1 to 7, as nifti1_io's
// need_nhdr_swap decides it; failing that, sizeof_hdr's.
std::optional<Fields> fieldsOf(const unsigned char* bytes, std::size_t count)
{
    if (count < kHeaderBytes) return std::nullopt;
    int sizeofHdr = 0, swappedHdr = 0;
    std::memcpy(&sizeofHdr, bytes, sizeof sizeofHdr);
    std::memcpy(&swappedHdr, bytes, sizeof swappedHdr);
    std::reverse(reinterpret_cast<unsigned char*>(&swappedHdr), reinterpret_cast<unsigned char*>(&swappedHdr) + 4);
    const bool magic = niftiMagic(bytes + 344);
    const int expected = static_cast<int>(kHeaderBytes);
    if (sizeofHdr != expected && swappedHdr != expected && !magic) return std::nullopt;
    const Fields native(bytes, false), swapped(bytes, true);
    if (native.s(40) >= 1 && native.s(40) <= 7) return native;
    if (swapped.s(40) >= 1 && swapped.s(40) <= 7) return swapped;
    return sizeofHdr == expected || swappedHdr != expected ? native : swapped;
}

// The first non-finite float among `count` at `offset`, by name, or "".
std::string nonFinite(const Fields& h, std::size_t offset, int count, const char* name)
{
    for (int k = 0; k < count; ++k)
        if (!std::isfinite(h.f(offset + static_cast<std::size_t>(4 * k)))) return std::string(name) + "[" + std::to_string(k) + "]";
    return "";
}

// The first float among `count` at `offset` beyond +-limit, by name and value, or "". ITK's
// orientation code does not return on a transform with an entry near FLT_MAX (found by fuzzing).
std::string beyond(const Fields& h, std::size_t offset, int count, const char* name, double limit)
{
    for (int k = 0; k < count; ++k) {
        const float v = h.f(offset + static_cast<std::size_t>(4 * k));
        if (std::abs(v) > limit) {
            std::ostringstream out;
            out << name << "[" << k << "] is " << v << ", beyond +-" << limit;
            return out.str();
        }
    }
    return "";
}

// 348 bytes of header from a .nii, .nii.gz or .hdr; nothing when the file is shorter.
std::optional<std::vector<unsigned char>> headerBytes(const std::filesystem::path& path)
{
    gzFile in = gzopen(path.c_str(), "rb");  // reads plain files as they are
    if (!in) throw IoError("'" + path.string() + "': cannot open");
    std::vector<unsigned char> header(kHeaderBytes);
    const int got = gzread(in, header.data(), static_cast<unsigned>(header.size()));
    gzclose(in);
    if (got < static_cast<int>(kHeaderBytes)) return std::nullopt;  // ITK reports the short file
    return header;
}

}  // namespace

std::string niftiHeaderProblem(const unsigned char* bytes, std::size_t count)
{
    const auto h = fieldsOf(bytes, count);
    if (!h) return "";
    const short dims = h->s(40);
    if (dims < 1 || dims > 7) return "dim[0] is " + std::to_string(dims) + ", not 1 to 7";
    for (int a = 1; a <= dims; ++a)
        if (h->s(40 + static_cast<std::size_t>(2 * a)) < 1)
            return "dim[" + std::to_string(a) + "] is " + std::to_string(h->s(40 + static_cast<std::size_t>(2 * a)));
    std::string bad = nonFinite(*h, 76, 8, "pixdim");
    if (bad.empty() && h->s(252) > 0) bad = nonFinite(*h, 256, 6, "quatern/qoffset");
    if (bad.empty() && h->s(254) > 0) bad = nonFinite(*h, 280, 12, "srow");
    if (bad.empty()) bad = nonFinite(*h, 112, 2, "scl_slope/scl_inter");
    if (!bad.empty()) return bad + " is not a finite number";
    // A kilometre: no scanner's voxel, offset or axis is longer.
    constexpr double kMillimetres = 1e6;
    if (h->s(252) > 0) bad = beyond(*h, 76, 4, "pixdim", kMillimetres);  // [0] is qfac, +-1
    if (bad.empty() && h->s(252) > 0) bad = beyond(*h, 256, 6, "quatern/qoffset", kMillimetres);
    if (bad.empty() && h->s(254) > 0) bad = beyond(*h, 280, 12, "srow", kMillimetres);
    return bad.empty() ? "" : bad + " mm";
}

void checkNiftiHeader(const std::filesystem::path& path)
{
    const auto header = headerBytes(path);
    if (!header) return;
    if (const std::string problem = niftiHeaderProblem(header->data(), header->size()); !problem.empty())
        throw IoError("'" + path.string() + "': a broken NIfTI header: " + problem);
}

std::optional<NiftiOrientation> niftiOrientation(const unsigned char* bytes, std::size_t count)
{
    const auto fields = fieldsOf(bytes, count);
    if (!fields) return std::nullopt;  // NIfTI-2, or not NIfTI
    const Fields& h = *fields;
    glm::ivec3 size;
    glm::dvec3 pixdim;
    for (int a = 0; a < 3; ++a) {
        const short n = h.s(42 + static_cast<std::size_t>(2 * a));
        size[a] = n > 0 ? n : 1;
        const float p = h.f(80 + static_cast<std::size_t>(4 * a));
        pixdim[a] = std::isfinite(p) && p > 0 ? p : 1.0;  // nibabel and FSL take a zero or missing pixdim as 1
    }
    const short qcode = h.s(252), scode = h.s(254);
    NiftiOrientation out;
    const char* used = scode > 0 ? "sform" : qcode > 0 ? "qform" : "Analyze default";
    try {
        if (scode > 0) {
            out.geometry = geometryOf(sform(h), size);
            out.method = "sform (" + codeName(scode) + ")" + (qcode > 0 ? ", preferred to the qform" : "");
        } else if (qcode > 0) {
            out.geometry = geometryOf(qform(h, pixdim), size);
            out.method = "qform (" + codeName(qcode) + ")";
        } else {
            out.geometry = geometryOf(analyzeDefault(pixdim, size), size);
            out.method = "neither sform nor qform: the Analyze default (x flipped, centred)";
        }
    } catch (const IoError& e) {
        throw IoError(std::string("its ") + used + " " + e.what());
    }
    return out;
}

std::optional<NiftiOrientation> readNiftiOrientation(const std::filesystem::path& path)
{
    const auto header = headerBytes(path);
    if (!header) return std::nullopt;
    try {
        return niftiOrientation(header->data(), header->size());
    } catch (const IoError& e) {
        throw IoError("'" + path.string() + "': " + e.what());
    }
}

}  // namespace mgr
