#pragma once
// 3D Slicer's segmentations (.seg.nrrd): one NRRD whose first axis, when there are several, is
// the layer; segments named by Segment<N>_Name/Color/Layer/LabelValue keys (docs/io.md).
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "runtime/model/volume.h"

namespace mgr {

struct Segment {
    std::string id;    // Segment<N>_ID
    std::string name;  // Segment<N>_Name
    std::optional<glm::vec3> color;  // Segment<N>_Color, RGB in [0, 1]
    int layer = 0;       // Segment<N>_Layer: the component that holds it
    int labelValue = 1;  // Segment<N>_LabelValue: its value in that layer
};

// The segments the key/value pairs describe, by N; empty when there are none. Throws IoError
// (prefixed by `where`) on a malformed number or colour.
std::vector<Segment> parseSegments(const std::map<std::string, std::string>& keys, const std::string& where);

// A label volume from a segmentation's layers (the components of `layers`). With `layer`, that
// layer alone; otherwise all layers merged, each segment keeping its label value unless another
// segment has it (then it gets the next free value). Where segments of two layers overlap, the
// later layer's wins and `overlaps` gets a sentence for each pair. The table names and colours
// every segment. Throws IoError on a segment whose layer the file does not have.
Labels labelsFromSegments(const Volume& layers, const std::vector<Segment>& segments, std::optional<int> layer,
                          const std::string& where, std::vector<std::string>& overlaps);

// Slicer's keys for a label volume: one segment per value present (except 0), in layer 0,
// named and coloured by the table, with its extent.
std::map<std::string, std::string> segmentKeys(const Labels& labels);

bool isSegmentationFile(const std::filesystem::path& path);  // "*.seg.nrrd"

}  // namespace mgr
