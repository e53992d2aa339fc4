#pragma once
// DICOM series in a folder tree or a DICOMDIR: found by SeriesInstanceUID, ordered along the
// slice normal, checked for gaps and uneven spacing before any pixel is read (docs/io.md).
#include <filesystem>
#include <string>
#include <vector>

namespace mgr {

struct DicomSeries {
    std::string uid;          // SeriesInstanceUID (0020,000E)
    std::string description;  // SeriesDescription (0008,103E)
    std::string modality;     // (0008,0060)
    int number = 0;           // SeriesNumber (0020,0011)
    int rows = 0, columns = 0;
    std::vector<std::filesystem::path> files;  // ordered along the slice normal
    std::vector<double> positions;             // each file's position along the normal, mm
    // Why the files do not make one volume (sizes, orientations, a gap, uneven spacing,
    // slices at one position), or "": a listing shows it, reading it is an error.
    std::string problem;
    // One line for listings: "1.2.3… 'T1 axial' MR, 3 files, 16 x 16".
    std::string summary() const;
};

// Every series under `where`: a folder (searched recursively, at most 16 levels and 100 000
// files) or a DICOMDIR file (the files its records name). Files that are not DICOM images are
// skipped. Series are ordered by SeriesNumber, then UID. Throws IoError when none is found.
std::vector<DicomSeries> findDicomSeries(const std::filesystem::path& where);

// The series `choice` names (its UID, its description, or its SeriesNumber as text); with an
// empty choice, the only series. Throws IoError listing the series when the choice is empty
// and there are several, when nothing matches, or when the series has a problem.
const DicomSeries& chooseSeries(const std::vector<DicomSeries>& series, const std::string& choice,
                                const std::filesystem::path& where);

// A DICOMDIR: its MediaStorageSOPClassUID is Media Storage Directory Storage.
bool isDicomdir(const std::filesystem::path& file);

}  // namespace mgr
