#pragma once
// A scene kept live for the viewer: reloaded from its files and the panels' edits, evaluated
// as far as possible on a worker thread, and never lost to a bad edit. Until a reload
// succeeds, the last good scene keeps rendering and the error is kept for the overlay.
#include <atomic>
#include <chrono>
#include <functional>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "runtime/engine/evaluator.h"
#include "runtime/live/controls.h"
#include "runtime/live/histogram.h"
#include "runtime/render/frame.h"

namespace mgr {

// A layout around the scene's view (the viewer's slice layouts, tools/viewer): nodes to add to
// the scene (LoadOptions::addedNodes) and the one of them to show.
struct Layout {
    std::string nodes;
    std::string view;
};
// Makes the layout `name` for a loaded scene whose view is `view`; `evaluate` gives a node's
// output (GL-free nodes only: it runs on the worker). Throws SceneError when it cannot.
using LayoutMaker = std::function<Layout(const std::string& name, const Scene& scene, const Graph& graph, const std::string& view,
                                         const std::function<PortValuePtr(const std::string&)>& evaluate)>;

struct LiveOptions {
    std::filesystem::path scene;
    std::vector<std::string> overrides;             // --set
    std::optional<std::filesystem::path> cacheDir;  // the disk cache; none: memory only
    std::string view;                               // --view; empty: the scene's output view
    LayoutMaker layout;                             // for setLayout; none: the scene's view only
};

class LiveScene {
public:
    explicit LiveScene(LiveOptions options);
    ~LiveScene();
    LiveScene(const LiveScene&) = delete;
    LiveScene& operator=(const LiveScene&) = delete;

    // Asks for a reload from the files and the current edits. Parsing, checking and every node
    // that needs no GL (loading, segmenting, catalogs) run on a worker thread; a reload asked
    // for while one runs follows it.
    void reload();
    // On the GL thread, once a frame: finishes a reload whose worker is done (the GL nodes).
    // True when the source or the error changed.
    bool poll();
    bool busy() const { return worker_.joinable() || queued_; }

    std::shared_ptr<const FrameSource> source() const { return source_; }  // the last good one
    const Scene* scene() const { return scene_.get(); }                     // the last good one
    const Graph* graph() const { return graph_.get(); }
    // The last good scene's panel controls, made when it was adopted: the schema registry is
    // the worker's while a reload runs, so the GL thread does not read it then.
    const std::vector<NodeControls>& controls() const { return controls_; }
    const std::string& view() const { return view_; }
    // The last reload's error ("file:line:col: error: node 'id': field: message"); empty after
    // a success.
    const std::string& error() const { return error_; }
    int generation() const { return generation_; }  // counts the sources adopted
    int reloadsDone() const { return reloadsDone_; }  // counts the reloads finished, good or not
    double lastReloadMs() const { return lastReloadMs_; }  // reload() to adoption
    const EvalStats& stats() const { return evaluator_->stats(); }  // of the last reload
    const Evaluator& evaluator() const { return *evaluator_; }      // GL thread, between reloads
    // The scene file, every file its nodes read, shader libraries and templates: what to watch.
    const std::vector<std::filesystem::path>& files() const { return files_; }
    const std::filesystem::path& path() const { return options_.scene; }

    // The histogram of the volume a node's values apply to (a transfer function's), for the
    // last good scene; computed once per adopted scene. Null when no volume feeds it.
    const ValueHistogram* histogramFor(const std::string& nodeId) const;

    // Panel edits, "node.key" -> value, applied over the file (as --set is); then reload().
    void setEdit(const std::string& key, const Json& value);
    void clearEdits() { edits_.clear(); }
    // The layout to show around the scene's view (LiveOptions::layout), "" for the scene's own
    // view; then reload(). Edits of the layout's nodes (slice drags) are the layout's: kept
    // apart from the scene's (not in edits() or editTexts()), and dropped with it.
    void setLayout(const std::string& name)
    {
        if (name != layout_) layoutEdits_.clear();
        layout_ = name;
    }
    const std::string& layout() const { return layout_; }
    const std::map<std::string, Json>& edits() const { return edits_; }
    std::vector<std::string> editTexts() const;  // "node.key=value"

private:
    struct Attempt {
        std::unique_ptr<Scene> scene;
        std::unique_ptr<Graph> graph;
        std::string view;
        std::string error;
        std::vector<std::filesystem::path> files;
        std::vector<std::string> layoutNodes;  // the ids the layout added
    };
    void start();
    Attempt prepare(const std::vector<std::string>& edits, const std::string& layout, const std::vector<std::string>& layoutEdits);
    void adopt(Attempt attempt);

    LiveOptions options_;
    SchemaRegistry schemas_;
    std::unique_ptr<Evaluator> evaluator_;
    std::unique_ptr<Scene> scene_;
    std::unique_ptr<Graph> graph_;
    std::shared_ptr<const FrameSource> source_;
    std::string view_, error_;
    std::vector<std::filesystem::path> files_;
    std::vector<NodeControls> controls_;
    std::map<std::string, Json> edits_;
    std::string layout_;
    std::map<std::string, Json> layoutEdits_;
    std::vector<std::string> layoutNodes_;  // of the adopted scene
    mutable std::map<std::string, std::optional<ValueHistogram>> histograms_;  // of this generation
    int generation_ = 0;
    int reloadsDone_ = 0;
    double lastReloadMs_ = 0;

    std::thread worker_;
    std::atomic<bool> done_{false};
    bool queued_ = false;
    Attempt pending_;
    std::chrono::steady_clock::time_point asked_, started_;
};

// What a scene reads: its file and each node's files, resolved, without duplicates.
std::vector<std::filesystem::path> sceneFiles(const Scene& scene, const SchemaRegistry& schemas);

}  // namespace mgr
