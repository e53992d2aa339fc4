#include "tools/viewer/layouts.h"

#include <algorithm>

#include "runtime/engine/scene_error.h"
#include "runtime/live/histogram.h"
#include "tools/cli/session.h"

namespace mgr::viewer {

namespace {

const std::string kPrefix = "layout_";

}  // namespace

const std::vector<std::string>& layoutNames()
{
    static const std::vector<std::string> kNames{"scene", "four_up", "axial", "coronal", "sagittal"};
    return kNames;
}

Layout makeLayout(const std::string& name, const Scene& scene, const Graph& graph, const std::string& view,
                  const std::function<PortValuePtr(const std::string&)>& evaluate)
{
    const auto& names = layoutNames();
    if (std::find(names.begin() + 1, names.end(), name) == names.end())
        throw SceneError({"viewer layout", 0, 0}, "", "", "unknown layout '" + name + "' (four_up, axial, coronal or sagittal)");
    const std::string viewNode = splitReference(view).first;
    const auto volume = volumeUpstream(graph, viewNode);
    if (!volume)
        throw SceneError({scene.path, 0, 0}, viewNode, "", "the " + name + " layout shows slices of a volume, and none feeds this view");
    const auto value = std::dynamic_pointer_cast<const Volume>(evaluate(*volume));
    if (!value) throw SceneError({scene.path, 0, 0}, viewNode, "", "'" + *volume + "' gave no volume for the " + name + " layout");
    Layout layout;
    layout.nodes = cli::sliceNodes(kPrefix, *volume, *value);
    if (name == "four_up") {
        layout.nodes += "  " + kPrefix + "four_up: {type: compositor.tiles, views: [" + viewNode + ", " + kPrefix + "axial, " + kPrefix +
                        "coronal, " + kPrefix + "sagittal]}\n";
    }
    layout.view = kPrefix + name;
    return layout;
}

}  // namespace mgr::viewer
