#pragma once
// A scene's `output` block as a frame request, and the compositor it shows.
#include "runtime/render/frame.h"
#include "runtime/engine/scene.h"

namespace mgr {

// Size, background and camera from `output` (defaults from the scene schema).
FrameRequest outputRequest(const Scene& scene);

// `requested`, else output.view, else the last node whose output is a frame. SceneError if none.
std::string outputView(const Scene& scene, const std::string& requested = "");

}  // namespace mgr
