#include "runtime/io/dicom_series.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcmetinf.h>
#include <dcmtk/dcmdata/dcuid.h>
#include <glm/glm.hpp>

#include "runtime/base/paths.h"
#include "runtime/io/dcmtk_text.h"
#include "runtime/engine/scene_error.h"

namespace mgr {
namespace fs = std::filesystem;

namespace {

constexpr int kMaxDepth = 16;
constexpr std::size_t kMaxFiles = 100000;

std::string stringOf(DcmItem& item, const DcmTagKey& tag)
{
    OFString value;
    item.findAndGetOFStringArray(tag, value);
    return dcmtkText(value);
}

// A DICOM file has "DICM" after a 128-byte preamble; older ones start with a group 0002 or
// 0008 element. Anything else is not worth handing to a parser.
bool looksLikeDicom(const fs::path& file)
{
    std::ifstream in(file, std::ios::binary);
    char head[132] = {};
    in.read(head, sizeof head);
    const auto got = in.gcount();
    if (got == 132 && std::string(head + 128, 4) == "DICM") return true;
    return got >= 8 && (head[0] == 0x02 || head[0] == 0x08) && head[1] == 0x00;
}

bool load(DcmFileFormat& dicom, const fs::path& file)
{
    // Elements longer than 4 KiB (pixel data) stay on disk.
    return dicom.loadFile(OFFilename(file.c_str()), EXS_Unknown, EGL_noChange, 4096, ERM_autoDetect).good();
}

struct Slice {
    fs::path file;
    std::string uid, description, modality;
    int number = 0, rows = 0, columns = 0, frames = 1;
    bool placed = false;  // has ImagePositionPatient and ImageOrientationPatient
    glm::dvec3 position{0.0}, normal{0.0};
};

std::optional<Slice> readSlice(const fs::path& file)
{
    DcmFileFormat dicom;
    if (!looksLikeDicom(file) || !load(dicom, file)) return std::nullopt;
    DcmDataset& ds = *dicom.getDataset();
    Uint16 rows = 0, columns = 0;
    if (ds.findAndGetUint16(DCM_Rows, rows).bad() || ds.findAndGetUint16(DCM_Columns, columns).bad() ||
        !ds.tagExists(DCM_PixelData))
        return std::nullopt;  // not an image: a structure set, a plan, a report, a DICOMDIR
    Slice s;
    s.file = file;
    s.rows = rows;
    s.columns = columns;
    s.uid = stringOf(ds, DCM_SeriesInstanceUID);
    if (s.uid.empty()) s.uid = "(no SeriesInstanceUID) " + file.string();
    s.description = stringOf(ds, DCM_SeriesDescription);
    s.modality = stringOf(ds, DCM_Modality);
    Sint32 number = 0;
    if (ds.findAndGetSint32(DCM_SeriesNumber, number).good()) s.number = number;
    Sint32 frames = 1;
    if (ds.findAndGetSint32(DCM_NumberOfFrames, frames).good()) s.frames = std::max<Sint32>(frames, 1);
    double p[3], o[6];
    bool ok = true;
    for (unsigned long k = 0; k < 3; ++k) ok = ok && ds.findAndGetFloat64(DCM_ImagePositionPatient, p[k], k).good();
    for (unsigned long k = 0; k < 6; ++k) ok = ok && ds.findAndGetFloat64(DCM_ImageOrientationPatient, o[k], k).good();
    if (ok) {
        const glm::dvec3 n = glm::cross(glm::dvec3(o[0], o[1], o[2]), glm::dvec3(o[3], o[4], o[5]));
        if (glm::length(n) > 1e-6) {
            s.placed = true;
            s.position = glm::dvec3(p[0], p[1], p[2]);
            s.normal = glm::normalize(n);
        }
    }
    return s;
}

// A DICOMDIR names its files by ReferencedFileID (0004,1500), components separated by '\',
// relative to the DICOMDIR's folder.
std::vector<fs::path> dicomdirFiles(const fs::path& dicomdir)
{
    DcmFileFormat dicom;
    if (!load(dicom, dicomdir)) throw IoError(quoted(dicomdir) + ": cannot read this DICOMDIR");
    DcmSequenceOfItems* records = nullptr;
    if (dicom.getDataset()->findAndGetSequence(DCM_DirectoryRecordSequence, records).bad() || !records)
        throw IoError(quoted(dicomdir) + ": a DICOMDIR without a DirectoryRecordSequence (0004,1220)");
    std::vector<fs::path> files;
    for (unsigned long i = 0; i < records->card(); ++i) {
        const std::string id = stringOf(*records->getItem(i), DCM_ReferencedFileID);
        if (id.empty()) continue;
        fs::path file = dicomdir.parent_path();
        std::stringstream parts(id);
        for (std::string part; std::getline(parts, part, '\\');)
            if (!part.empty() && part != "." && part != "..") file /= part;
        std::error_code ec;
        if (fs::is_regular_file(file, ec)) files.push_back(file);
    }
    return files;
}

std::vector<fs::path> folderFiles(const fs::path& folder)
{
    std::vector<fs::path> files;
    std::error_code ec;
    fs::recursive_directory_iterator it(folder, fs::directory_options::skip_permission_denied, ec), end;
    if (ec) throw IoError(quoted(folder) + ": cannot list the folder: " + ec.message());
    for (; it != end; it.increment(ec)) {
        if (ec) throw IoError(quoted(folder) + ": cannot list the folder: " + ec.message());
        if (it.depth() >= kMaxDepth) it.disable_recursion_pending();
        std::error_code typeError;
        if (!it->is_regular_file(typeError)) continue;  // folders, links to folders, FIFOs, devices
        files.push_back(it->path());
        if (files.size() > kMaxFiles)
            throw IoError(quoted(folder) + ": more than " + std::to_string(kMaxFiles) +
                          " files under this folder; name the series' own folder");
    }
    std::sort(files.begin(), files.end());
    return files;
}

std::string problemOf(const std::vector<Slice>& slices);

// Orders a series' slices along their normal; a series without positions keeps file order.
DicomSeries makeSeries(std::vector<Slice> slices)
{
    const bool placed = problemOf(slices).empty() &&
                        std::all_of(slices.begin(), slices.end(), [](const Slice& s) { return s.placed; });
    const glm::dvec3 normal = slices.front().normal;
    auto along = [&](const Slice& s) { return glm::dot(s.position, normal); };
    if (placed)
        std::stable_sort(slices.begin(), slices.end(), [&](const Slice& a, const Slice& b) { return along(a) < along(b); });
    DicomSeries series;
    series.uid = slices.front().uid;
    series.description = slices.front().description;
    series.modality = slices.front().modality;
    series.number = slices.front().number;
    series.rows = slices.front().rows;
    series.columns = slices.front().columns;
    for (const Slice& s : slices) {
        series.files.push_back(s.file);
        if (placed) series.positions.push_back(along(s));
    }
    return series;
}

std::string fileName(const fs::path& file) { return quoted(file.filename()); }

// Why the slices of one series do not make one volume, or "": they must agree in size and
// orientation, a multi-frame file must be a series of its own, and several files need positions.
std::string problemOf(const std::vector<Slice>& slices)
{
    const Slice& first = slices.front();
    for (const Slice& s : slices) {
        const std::string pair = fileName(first.file) + " and " + fileName(s.file);
        if (s.rows != first.rows || s.columns != first.columns)
            return pair + " differ in size (" + std::to_string(first.columns) + " x " + std::to_string(first.rows) +
                   " vs " + std::to_string(s.columns) + " x " + std::to_string(s.rows) + ")";
        if (s.placed != first.placed || (s.placed && glm::length(s.normal - first.normal) > 1e-3))
            return pair + " are oriented differently (a localizer?)";
        if (slices.size() > 1 && s.frames > 1) return fileName(s.file) + " holds several frames, and the series has other files";
    }
    if (slices.size() > 1 && !first.placed)
        return std::to_string(slices.size()) + " files without ImagePositionPatient/ImageOrientationPatient: their order is unknown";
    return "";
}

// Slices at one spacing, or why not: two slices at one position, a gap or uneven spacing (a
// step more than 1 % or 0.01 mm from the median step).
std::string spacingProblem(const DicomSeries& series)
{
    const auto& p = series.positions;
    if (p.size() < 2) return "";
    std::vector<double> steps;
    for (std::size_t k = 0; k + 1 < p.size(); ++k) steps.push_back(p[k + 1] - p[k]);
    std::vector<double> sorted = steps;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2), sorted.end());
    const double median = sorted[sorted.size() / 2];
    for (std::size_t k = 0; k < steps.size(); ++k) {
        const std::string pair = fileName(series.files[k]) + " and " + fileName(series.files[k + 1]);
        std::ostringstream text;
        if (steps[k] < 1e-3) {
            text << pair << " lie at the same position (" << p[k] << " mm along the normal): several echoes, phases or "
                 << "times in one series?";
            return text.str();
        }
        if (std::abs(steps[k] - median) > std::max(0.01 * median, 0.01)) {
            text << "uneven slice spacing: " << pair << " are " << steps[k] << " mm apart, the series' other slices "
                 << median << " mm (a gap, a missing slice or a scout in the series)";
            return text.str();
        }
    }
    return "";
}

}  // namespace

std::string DicomSeries::summary() const
{
    std::ostringstream out;
    out << "#" << number << " " << uid;
    if (!description.empty()) out << " '" << description << "'";
    if (!modality.empty()) out << " " << modality;
    out << ", " << files.size() << (files.size() == 1 ? " file" : " files") << ", " << columns << " x " << rows;
    if (!problem.empty()) out << " (not one volume: " << problem << ")";
    return out.str();
}

bool isDicomdir(const fs::path& file)
{
    quietDcmtk();
    std::error_code ec;
    if (!fs::is_regular_file(file, ec) || !looksLikeDicom(file)) return false;
    DcmFileFormat dicom;
    if (!load(dicom, file)) return false;
    OFString sopClass;
    dicom.getMetaInfo()->findAndGetOFString(DCM_MediaStorageSOPClassUID, sopClass);
    return dcmtkText(sopClass) == UID_MediaStorageDirectoryStorage;
}

std::vector<DicomSeries> findDicomSeries(const fs::path& where)
{
    quietDcmtk();
    std::error_code ec;
    const bool folder = fs::is_directory(where, ec);
    const auto files = folder ? folderFiles(where) : dicomdirFiles(where);
    std::map<std::string, std::vector<Slice>> byUid;
    for (const fs::path& file : files)
        if (auto slice = readSlice(file)) byUid[slice->uid].push_back(std::move(*slice));
    if (byUid.empty())
        throw IoError(quoted(where) + (folder ? ": no DICOM images in this folder or below it"
                                              : ": this DICOMDIR names no DICOM images that exist"));
    std::vector<DicomSeries> series;
    for (auto& [uid, slices] : byUid) {
        const std::string problem = problemOf(slices);
        series.push_back(makeSeries(std::move(slices)));
        series.back().problem = problem.empty() ? spacingProblem(series.back()) : problem;
    }
    std::stable_sort(series.begin(), series.end(),
                     [](const DicomSeries& a, const DicomSeries& b) { return a.number < b.number; });
    return series;
}

const DicomSeries& chooseSeries(const std::vector<DicomSeries>& series, const std::string& choice, const fs::path& where)
{
    auto listing = [&] {
        std::string text;
        for (const auto& s : series) text += "\n  " + s.summary();
        return text;
    };
    if (choice.empty()) {
        if (series.size() == 1) return chooseSeries(series, series.front().uid, where);
        throw IoError(quoted(where) + ": " + std::to_string(series.size()) +
                      " DICOM series here; pick one with 'series:' in a scene or --series (its UID, description or number):" + listing());
    }
    std::vector<const DicomSeries*> matches;
    for (const auto& s : series)
        if (s.uid == choice || s.description == choice || std::to_string(s.number) == choice) matches.push_back(&s);
    if (matches.size() == 1) {
        const DicomSeries& s = *matches.front();
        if (!s.problem.empty()) throw IoError(quoted(where) + ": series " + s.uid + ": " + s.problem);
        return s;
    }
    throw IoError(quoted(where) + ": " + (matches.empty() ? "no DICOM series is '" : "several DICOM series are '") +
                  choice + "'; the series here:" + listing());
}

}  // namespace mgr
