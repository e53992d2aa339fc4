#pragma once
// A scene's `output` block as a frame request, the compositor it shows, and its named cameras
// and camera paths.
#include <optional>

#include "runtime/render/camera_path.h"
#include "runtime/render/frame.h"
#include "runtime/engine/scene.h"

namespace mgr {

// Size, background and camera from `output` (defaults from the scene schema). Checks every
// named camera and path too: a SceneError names the first one that is wrong.
FrameRequest outputRequest(const Scene& scene);

// `requested`, else output.view, else the last node whose output is a frame. SceneError if none.
std::string outputView(const Scene& scene, const std::string& requested = "");

// The names in output.cameras and output.paths, in file order.
std::vector<std::string> cameraNames(const Scene& scene);
std::vector<std::string> pathNames(const Scene& scene);

// output.cameras.NAME, output.paths.NAME; nullopt when there is none.
std::optional<Camera> namedCamera(const Scene& scene, const std::string& name);
std::optional<CameraPath> namedPath(const Scene& scene, const std::string& name);

}  // namespace mgr
