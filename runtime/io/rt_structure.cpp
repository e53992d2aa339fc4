#include "runtime/io/rt_structure.h"

#include <cstdint>
#include <map>

#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmrt/drtstrct.h>

#include "runtime/base/limits.h"
#include "runtime/io/dcmtk_text.h"
#include "runtime/base/paths.h"
#include "runtime/base/text.h"
#include "runtime/engine/scene_error.h"

namespace mgr {
namespace fs = std::filesystem;

namespace {

std::optional<glm::vec3> displayColor(DRTROIContourSequence::Item& item)
{
    Sint32 rgb[3];
    for (unsigned long k = 0; k < 3; ++k)
        if (item.getROIDisplayColor(rgb[k], k).bad()) return std::nullopt;
    return glm::clamp(glm::vec3(rgb[0], rgb[1], rgb[2]) / 255.0f, 0.0f, 1.0f);
}

// One contour's points; only closed planar contours enclose an area.
void readContour(const std::string& where, DRTContourSequence::Item& c, RtRoi& roi)
{
    OFString type;
    c.getContourGeometricType(type);
    if (dcmtkText(type) != "CLOSED_PLANAR") {
        ++roi.otherContours;
        return;
    }
    OFVector<Float64> xyz;
    c.getContourData(xyz);
    if (xyz.size() % 3 != 0)
        throw IoError(where + ": contour data holds " + std::to_string(xyz.size()) + " numbers, not x, y, z triples");
    std::vector<glm::dvec3> points;
    for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) points.emplace_back(xyz[i], xyz[i + 1], xyz[i + 2]);
    if (points.size() < 3) {
        ++roi.otherContours;  // a closed contour of one or two points has no area
        return;
    }
    roi.contours.push_back(std::move(points));
}

void readRois(const std::string& file, DRTStructureSetIOD& rt, RtStructureSet& set)
{
    std::map<int, std::size_t> byNumber;
    auto& rois = rt.getStructureSetROISequence();
    for (std::size_t i = 0; i < rois.getNumberOfItems(); ++i) {  // (gotoNextItem passes the end as good)
        auto& item = rois.getItem(i);
        RtRoi roi;
        OFString name;
        if (item.getROINumber(roi.number).bad())
            throw IoError(file + ": an ROI of the StructureSetROISequence has no ROI Number (3006,0022)");
        item.getROIName(name);
        roi.name = dcmtkText(name);
        if (roi.name.empty()) roi.name = "ROI " + std::to_string(roi.number);
        if (byNumber.count(roi.number))
            throw IoError(file + ": ROI number " + std::to_string(roi.number) + " is defined twice");
        byNumber[roi.number] = set.rois.size();
        set.rois.push_back(std::move(roi));
    }
    auto& contours = rt.getROIContourSequence();
    for (std::size_t i = 0; i < contours.getNumberOfItems(); ++i) {
        auto& item = contours.getItem(i);
        Sint32 number = 0;
        if (item.getReferencedROINumber(number).bad())
            throw IoError(file + ": an item of the ROIContourSequence has no Referenced ROI Number (3006,0084)");
        const auto found = byNumber.find(number);
        if (found == byNumber.end())
            throw IoError(file + ": contours for ROI number " + std::to_string(number) +
                          ", which the StructureSetROISequence does not define");
        RtRoi& roi = set.rois[found->second];
        if (!roi.color) roi.color = displayColor(item);
        const std::string where = file + ": ROI '" + roi.name + "'";
        auto& sequence = item.getContourSequence();
        for (std::size_t k = 0; k < sequence.getNumberOfItems(); ++k) readContour(where, sequence.getItem(k), roi);
    }
}

}  // namespace

const RtRoi* RtStructureSet::find(const std::string& name) const
{
    for (const auto& roi : rois)
        if (roi.name == name) return &roi;
    return nullptr;
}

RtStructureSet readStructureSet(const fs::path& path)
{
    quietDcmtk();
    const std::string file = quoted(path);
    std::error_code ec;
    if (!fs::exists(path, ec)) throw IoError(file + ": no such file");
    checkRegularFile(path, UINT64_MAX);
    DcmFileFormat dicom;
    const OFCondition loaded = dicom.loadFile(path.c_str());
    if (loaded.bad()) throw IoError(file + ": not a DICOM file DCMTK can read (" + loaded.text() + ")");
    OFString modality;
    dicom.getDataset()->findAndGetOFString(DCM_Modality, modality);
    if (dcmtkText(modality) != "RTSTRUCT")
        throw IoError(file + ": a DICOM " + (modality.empty() ? std::string("file without a modality") : dcmtkText(modality)) +
                      ", not an RT Structure Set (RTSTRUCT)");
    DRTStructureSetIOD rt;
    const OFCondition read = rt.read(*dicom.getDataset());
    if (read.bad()) throw IoError(file + ": not a readable RT Structure Set (" + std::string(read.text()) + ")");
    RtStructureSet set;
    OFString label;
    rt.getStructureSetLabel(label);
    set.label = dcmtkText(label);
    readRois(file, rt, set);
    if (set.rois.empty()) throw IoError(file + ": the structure set defines no ROI");
    return set;
}

}  // namespace mgr
