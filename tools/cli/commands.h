#pragma once
#include <string>
#include <vector>

#include "tools/cli/session.h"

namespace mgr::cli {

// Each returns the process exit code: 0 ok, 2 bad input, 1 runtime failure.
int validateCommand(const std::vector<std::string>& scenes, const SceneOptions& options);
struct InfoOptions {
    bool dot = false;     // a scene's graph as Graphviz
    bool labels = false;  // count the label values of an integer volume
    std::string table;    // names for those values
    std::string series;   // a folder's or DICOMDIR's DICOM series to describe
};
int infoCommand(const std::string& file, const SceneOptions& options, const InfoOptions& info);
// `ras`: the point is in RAS (3D Slicer's world), not MGR's LPS.
int probeCommand(const SceneOptions& options, const std::string& node, const std::string& at, bool ras = false);
int exportCommand(const SceneOptions& options, const std::string& node, const std::string& output);

}  // namespace mgr::cli
