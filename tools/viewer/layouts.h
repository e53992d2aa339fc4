#pragma once
// The viewer's layouts (docs/viewer.md, "Layouts"): the scene's view beside greyscale axial,
// coronal and sagittal slices of the volume nearest upstream of it (four_up), or one of those
// slices alone, made of nodes added to the scene as it loads (LiveScene::setLayout).
#include <string>
#include <vector>

#include "runtime/live/live_scene.h"

namespace mgr::viewer {

// "scene" (the scene's own view), then the layouts makeLayout knows.
const std::vector<std::string>& layoutNames();

// The layout `name` around `view`; a SceneError when no volume feeds the view.
Layout makeLayout(const std::string& name, const Scene& scene, const Graph& graph, const std::string& view,
                  const std::function<PortValuePtr(const std::string&)>& evaluate);

}  // namespace mgr::viewer
