#pragma once
// `mgr view SCENE`: a GLFW window with Dear ImGui panels made from the nodes' schemas, hot
// reload of the scene, its GLSL and its data, and draft frames while the user drags.
#include <string>

#include "tools/cli/session.h"

namespace mgr::viewer {

struct ViewOptions {
    std::string size = "800x600";  // the picture, WxH; the window adds the panels' column
    std::string view;              // --view: the compositor; default output.view
    int frames = 0;                // > 0: draw this many frames, then exit
    std::string screenshot;        // with --frames: write the last frame here
    std::string script;            // timed actions (tools/viewer/script.h)
    double budgetMs = 50;          // frame time aimed at while dragging (20 fps)
    std::string series;            // --series: for a DICOM folder, the series to show
};

int viewCommand(const cli::SceneOptions& scene, const ViewOptions& options);

}  // namespace mgr::viewer
