#include "runtime/live/histogram.h"

#include <algorithm>
#include <deque>
#include <set>

namespace mgr {

ValueHistogram histogramOf(const Volume& volume, int bins)
{
    ValueHistogram h;
    h.counts.assign(static_cast<std::size_t>(std::max(bins, 1)), 0.0);
    if (volume.range.empty() || volume.voxelCount() == 0) return h;
    h.lo = volume.range[0].min;
    h.hi = volume.range[0].max > h.lo ? volume.range[0].max : h.lo + 1.0;
    const double scale = static_cast<double>(h.counts.size()) / (h.hi - h.lo);
    const auto last = static_cast<long>(h.counts.size()) - 1;
    for (std::size_t i = 0; i < volume.voxelCount(); ++i) {
        const double v = volume.at(i);
        if (v != v) continue;  // NaN
        h.counts[static_cast<std::size_t>(std::clamp(static_cast<long>((v - h.lo) * scale), 0L, last))] += 1.0;
    }
    return h;
}

namespace {

// Breadth first up the inputs from `queue`: the nearest volume edge.
std::optional<std::string> nearestVolume(const Graph& graph, std::deque<std::string> queue, std::set<std::string> seen)
{
    while (!queue.empty()) {
        const std::string id = queue.front();
        queue.pop_front();
        for (const Edge* e : graph.inputsOf(id)) {
            if (e->type == Volume::kType) return e->from + "." + e->port;
            if (seen.insert(e->from).second) queue.push_back(e->from);
        }
    }
    return std::nullopt;
}

}  // namespace

std::optional<std::string> volumeFeeding(const Graph& graph, const std::string& nodeId)
{
    std::deque<std::string> queue;
    std::set<std::string> seen{nodeId};
    for (const Edge& e : graph.edges())
        if (e.from == nodeId && seen.insert(e.to).second) queue.push_back(e.to);
    return nearestVolume(graph, queue, seen);
}

std::optional<std::string> volumeUpstream(const Graph& graph, const std::string& nodeId)
{
    return nearestVolume(graph, {nodeId}, {nodeId});
}

}  // namespace mgr
