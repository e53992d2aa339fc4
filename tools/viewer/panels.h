#pragma once
// Draws the controls of runtime/live/controls.h as Dear ImGui widgets.
#include <functional>
#include <string>
#include <vector>

#include "runtime/live/controls.h"
#include "runtime/live/histogram.h"

namespace mgr::viewer {

struct Edit {
    std::string key;  // "node.key"
    Json value;
};

// The histogram behind a node's curve (a transfer function's), or null.
using HistogramLookup = std::function<const ValueHistogram*(const std::string& nodeId)>;

// One collapsible section per node; returns the edits the user made this frame.
std::vector<Edit> drawControls(const std::vector<NodeControls>& nodes, const std::map<std::string, Json>& edits,
                               const HistogramLookup& histograms = {});

// `text` if it measures at most `width`, else "..." and as much of its end as fits (whole
// UTF-8 characters): paths keep their file names.
std::string elideStart(const std::string& text, float width, const std::function<float(const std::string&)>& measure);

// The transfer-function curve: drag points (value, opacity), double-click to add, right-click
// to remove, pick the selected point's colour, or take a preset; the data's histogram (log
// counts) behind it and value ticks below. True when `points` changed.
bool curveEditor(const std::string& id, Json& points, const ValueHistogram* histogram = nullptr);

// Preset transfer functions: "CT bone", "CT soft tissue" (HU) and "MR" (spread over lo..hi, the
// data's range), as rows of `rowSize` numbers: [value, r, g, b, a] or [value, a].
const std::vector<std::string>& transferPresets();
Json transferPreset(const std::string& name, std::size_t rowSize, double lo, double hi);

// Tick values for an axis from lo to hi: about `count` round numbers (1, 2 or 5 times 10^k apart).
std::vector<double> axisTicks(double lo, double hi, int count = 5);

}  // namespace mgr::viewer
