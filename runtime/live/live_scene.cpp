#include "runtime/live/live_scene.h"

#include <algorithm>
#include <iostream>

#include "runtime/live/watcher.h"
#include "runtime/render/output.h"

namespace mgr {

namespace fs = std::filesystem;

std::vector<fs::path> sceneFiles(const Scene& scene, const SchemaRegistry& schemas)
{
    std::vector<fs::path> files{fs::path(scene.path)};
    for (const auto& node : scene.nodes) {
        try {
            for (auto& f : nodeFiles(scene, node, schemas)) files.push_back(std::move(f));
        } catch (const std::exception&) {
            // A parameter that names no usable file: the evaluation reports it.
        }
    }
    for (auto& f : files) f = watchKey(f);
    std::sort(files.begin(), files.end());
    files.erase(std::unique(files.begin(), files.end()), files.end());
    return files;
}

LiveScene::LiveScene(LiveOptions options)
    : options_(std::move(options)), evaluator_(std::make_unique<Evaluator>(schemas_, options_.cacheDir))
{
    files_ = {watchKey(options_.scene)};
}

LiveScene::~LiveScene()
{
    if (worker_.joinable()) worker_.join();
}

void LiveScene::setEdit(const std::string& key, const Json& value)
{
    const std::string id = key.substr(0, key.find('.'));
    const bool ofLayout = std::find(layoutNodes_.begin(), layoutNodes_.end(), id) != layoutNodes_.end();
    (ofLayout ? layoutEdits_ : edits_)[key] = value;
}

namespace {

std::vector<std::string> texts(const std::map<std::string, Json>& edits)
{
    std::vector<std::string> out;
    for (const auto& [key, value] : edits) out.push_back(key + "=" + value.dump());  // JSON is YAML
    return out;
}

}  // namespace

std::vector<std::string> LiveScene::editTexts() const { return texts(edits_); }

void LiveScene::reload()
{
    if (!queued_) asked_ = std::chrono::steady_clock::now();
    queued_ = true;
    if (!worker_.joinable()) start();
}

void LiveScene::start()
{
    queued_ = false;
    done_ = false;
    evaluator_->resetStats();
    started_ = std::chrono::steady_clock::now();
    worker_ = std::thread([this, edits = editTexts(), layout = layout_, layoutEdits = texts(layoutEdits_)] {
        pending_ = prepare(edits, layout, layoutEdits);
        done_ = true;
    });
}

// On the worker: everything up to the GL nodes.
LiveScene::Attempt LiveScene::prepare(const std::vector<std::string>& edits, const std::string& layout,
                                      const std::vector<std::string>& layoutEdits)
{
    Attempt a;
    a.files = files_;
    try {
        LoadOptions load{.overrides = options_.overrides, .edits = edits, .addedNodes = {}};
        a.scene = std::make_unique<Scene>(loadScene(options_.scene, load, schemas_));
        a.files = sceneFiles(*a.scene, schemas_);
        a.graph = std::make_unique<Graph>(Graph::build(*a.scene));
        a.view = outputView(*a.scene, options_.view);
        outputRequest(*a.scene);  // its cameras and paths are checked
        if (!layout.empty() && options_.layout) {
            // The layout's nodes join the scene, which is loaded again with them.
            const auto evaluate = [&](const std::string& id) {
                evaluator_->check(*a.scene, *a.graph, EvalPart::WithoutGl);
                evaluator_->evaluate(*a.scene, *a.graph, {splitReference(id).first}, EvalPart::WithoutGl);
                return evaluator_->value(id);
            };
            const Layout made = options_.layout(layout, *a.scene, *a.graph, a.view, evaluate);
            load.addedNodes = made.nodes;
            load.edits.insert(load.edits.end(), layoutEdits.begin(), layoutEdits.end());
            auto with = std::make_unique<Scene>(loadScene(options_.scene, load, schemas_));
            for (const NodeSpec& n : with->nodes)
                if (!a.scene->find(n.id)) a.layoutNodes.push_back(n.id);
            a.scene = std::move(with);
            a.graph = std::make_unique<Graph>(Graph::build(*a.scene));
            a.view = made.view;
        }
        evaluator_->check(*a.scene, *a.graph, EvalPart::WithoutGl);
        evaluator_->evaluate(*a.scene, *a.graph, {splitReference(a.view).first}, EvalPart::WithoutGl);
    } catch (const SceneError& e) {
        a.error = e.format();
    } catch (const std::exception& e) {
        a.error = e.what();
    }
    return a;
}

bool LiveScene::poll()
{
    if (!worker_.joinable()) {
        if (queued_) start();
        return false;
    }
    if (!done_) return false;
    worker_.join();
    const int before = generation_;
    const std::string previousError = error_;
    adopt(std::move(pending_));
    pending_ = {};
    ++reloadsDone_;
    if (queued_) start();
    return generation_ != before || error_ != previousError;
}

// On the GL thread: the GL nodes, then the new scene replaces the old one.
void LiveScene::adopt(Attempt a)
{
    files_ = a.files;
    if (a.error.empty()) {
        try {
            evaluator_->evaluate(*a.scene, *a.graph, {splitReference(a.view).first});
            auto source = std::dynamic_pointer_cast<const FrameSource>(evaluator_->value(a.view));
            if (!source) throw RuntimeError("node '" + a.view + "' does not render frames");
            for (const auto& w : evaluator_->warnings(*a.scene, *a.graph)) std::cerr << "mgr view: " << w << "\n";
            controls_ = controlsOf(*a.scene, schemas_);  // of the scene's own nodes, not a layout's
            std::erase_if(controls_, [&](const NodeControls& c) {
                return std::find(a.layoutNodes.begin(), a.layoutNodes.end(), c.id) != a.layoutNodes.end();
            });
            layoutNodes_ = a.layoutNodes;
            source_ = std::move(source);
            scene_ = std::move(a.scene);
            graph_ = std::move(a.graph);
            view_ = a.view;
            error_.clear();
            histograms_.clear();
            ++generation_;
            lastReloadMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - asked_).count();
            return;
        } catch (const SceneError& e) {
            a.error = e.format();
        } catch (const std::exception& e) {
            a.error = e.what();
        }
    }
    if (a.error != error_) std::cerr << "mgr view: " << a.error << (source_ ? " (showing the last good scene)" : "") << "\n";
    error_ = a.error;
}

const ValueHistogram* LiveScene::histogramFor(const std::string& nodeId) const
{
    if (const auto found = histograms_.find(nodeId); found != histograms_.end())
        return found->second ? &*found->second : nullptr;
    if (!graph_ || busy()) return nullptr;  // the worker owns the evaluator while a reload runs
    std::optional<ValueHistogram>& slot = histograms_[nodeId];
    const auto reference = volumeFeeding(*graph_, nodeId);
    if (!reference) return nullptr;
    try {
        const auto volume = std::dynamic_pointer_cast<const Volume>(evaluator_->value(*reference));
        if (!volume || volume->type() != Volume::kType) return nullptr;
        slot = histogramOf(*volume);
        slot->source = *reference;
    } catch (const std::exception&) {
        return nullptr;  // not evaluated for this view
    }
    return &*slot;
}

}  // namespace mgr
