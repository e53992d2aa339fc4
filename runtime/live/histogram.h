#pragma once
// The histogram the transfer-function editor draws behind its curve: of the scalar volume whose
// values the function classifies, found by following the graph upstream (docs/viewer.md).
#include <optional>
#include <string>
#include <vector>

#include "runtime/engine/graph.h"
#include "runtime/model/volume.h"

namespace mgr {

struct ValueHistogram {
    std::string source;  // the volume's reference, "id.port"
    double lo = 0.0, hi = 1.0;  // the range the bins cover, in the volume's units
    std::vector<double> counts;  // voxels per bin
};

// Component 0's values in `bins` equal bins over its range.
ValueHistogram histogramOf(const Volume& volume, int bins = 128);

// The first volume (not labels) upstream of the nodes that read `nodeId`, nearest first, as
// "id.port"; none when no such volume feeds them.
std::optional<std::string> volumeFeeding(const Graph& graph, const std::string& nodeId);
// The nearest volume (not labels) upstream of `nodeId` itself (a compositor's), as "id.port".
std::optional<std::string> volumeUpstream(const Graph& graph, const std::string& nodeId);

}  // namespace mgr
