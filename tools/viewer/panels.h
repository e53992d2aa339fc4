#pragma once
// Draws the controls of runtime/live/controls.h as Dear ImGui widgets.
#include <functional>
#include <string>
#include <vector>

#include "runtime/live/controls.h"

namespace mgr::viewer {

struct Edit {
    std::string key;  // "node.key"
    Json value;
};

// One collapsible section per node; returns the edits the user made this frame.
std::vector<Edit> drawControls(const std::vector<NodeControls>& nodes, const std::map<std::string, Json>& edits);

// `text` if it measures at most `width`, else "..." and as much of its end as fits (whole
// UTF-8 characters): paths keep their file names.
std::string elideStart(const std::string& text, float width, const std::function<float(const std::string&)>& measure);

// The transfer-function curve: drag points (value, opacity), double-click to add, right-click
// to remove, pick the selected point's colour. True when `points` changed.
bool curveEditor(const std::string& id, Json& points);

}  // namespace mgr::viewer
