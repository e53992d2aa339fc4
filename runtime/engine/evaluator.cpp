#include "runtime/engine/evaluator.h"

#include <algorithm>
#include <new>
#include <set>

#include "runtime/base/hash.h"
#include "runtime/engine/node_context.h"

namespace mgr {

namespace fs = std::filesystem;

namespace {
// Part of every hash: results of another MGR version are never reused from disk.
constexpr const char* kEvaluatorVersion = "mgr-eval-1 " MGR_VERSION;
}  // namespace

std::vector<fs::path> nodeFiles(const Scene& scene, const NodeSpec& node, const SchemaRegistry& schemas)
{
    NodeContext context(scene, node, schemas);
    std::vector<fs::path> files;
    for (const auto& key : node.def->fileParams)
        if (context.has(key)) files.push_back(context.file(key));
    if (node.def->implicitFiles)
        for (auto& f : node.def->implicitFiles(node, scene)) files.push_back(std::move(f));
    return files;
}

Evaluator::Evaluator(const SchemaRegistry& schemas, std::optional<fs::path> cacheDir) : schemas_(schemas)
{
    if (cacheDir) disk_.emplace(*cacheDir);
}

void Evaluator::check(const Scene& scene, const Graph& graph, EvalPart part) const
{
    for (const auto& id : graph.order()) {
        const NodeSpec& node = *scene.find(id);
        NodeContext context(scene, node, schemas_);
        for (const auto& key : node.def->fileParams) {
            if (!context.has(key)) continue;
            const fs::path file = context.file(key);
            std::error_code ec;
            if (!fs::exists(file, ec))
                throw context.error(key, "cannot find '" + context.text(key) + "' (looked for " + file.string() + ")");
        }
        if (node.def->check && !(part == EvalPart::WithoutGl && needsGl(*node.def))) {
            try {
                node.def->check(context);
            } catch (const IoError& e) {
                throw context.error("", e.what());
            }
        }
    }
}

std::uint64_t Evaluator::nodeHash(const Scene& scene, const NodeSpec& node, const Graph& graph) const
{
    Hasher h;
    h.add(kEvaluatorVersion).add(node.type).add(node.params.dump());
    // Disk-cached nodes are pure data, shared by content across ids and scenes; the others'
    // outputs carry their id (a fragment's GLSL names and messages), so it is part of the key.
    if (node.def->cache != CachePolicy::Disk) h.add(node.id);
    for (const Edge* e : graph.inputsOf(node.id)) h.add(e->key).add(e->index).add(e->port).add(current_.at(e->from));
    for (const fs::path& file : nodeFiles(scene, node, schemas_)) h.add(fileStamp(file));
    return h.value();
}

InputValues Evaluator::gatherInputs(const Graph& graph, const std::string& id) const
{
    InputValues inputs;
    for (const Edge* e : graph.inputsOf(id)) {
        auto& slot = inputs[e->key];
        if (slot.size() <= e->index) slot.resize(e->index + 1);
        slot[e->index] = outputs(e->from).at(e->port);
    }
    return inputs;
}

Outputs Evaluator::run(NodeContext& context) const
{
    try {
        return context.node().def->evaluate(context);
    } catch (const IoError& e) {
        throw context.error("", e.what());
    } catch (const std::bad_alloc&) {
        throw RuntimeError("node '" + context.id() + "': out of memory");
    }
}

bool needsGl(const NodeTypeDef& def)
{
    return std::any_of(def.outputs.begin(), def.outputs.end(), [](const OutputDecl& o) { return o.type == PortType::Frame; });
}

void Evaluator::evaluate(const Scene& scene, const Graph& graph, const std::vector<std::string>& targets, EvalPart part)
{
    const std::vector<std::string> ids = targets.empty() ? graph.order() : graph.closure(targets);
    std::set<std::string> skipped;
    for (const auto& id : ids) {
        const NodeSpec& node = *scene.find(id);
        if (part == EvalPart::WithoutGl) {
            bool skip = needsGl(*node.def);
            for (const Edge* e : graph.inputsOf(id)) skip = skip || skipped.count(e->from);
            if (skip) {
                skipped.insert(id);
                continue;
            }
        }
        const std::uint64_t hash = nodeHash(scene, node, graph);
        current_[id] = hash;
        const NodePorts ports = portsOf(node, scene);
        defaultPort_[id] = ports.outputs.empty() ? "" : ports.outputs.front().name;
        if (memo_.count(hash)) {
            ++stats_.reused;
            continue;
        }
        const bool onDisk = disk_ && node.def->cache == CachePolicy::Disk;
        if (onDisk) {
            if (auto stored = disk_->load(hash)) {
                memo_[hash] = std::move(*stored);
                ++stats_.loaded;
                continue;
            }
        }
        NodeContext context(scene, node, schemas_, gatherInputs(graph, id));
        Outputs result = run(context);
        ++stats_.evaluated;
        if (onDisk) disk_->store(hash, result);
        memo_[hash] = std::move(result);
    }
    // Forget results no node of this scene refers to any more (an edited parameter's old value).
    for (auto it = memo_.begin(); it != memo_.end();) {
        bool used = false;
        for (const auto& [id, h] : current_) used = used || h == it->first;
        it = used ? std::next(it) : memo_.erase(it);
    }
}

const Outputs& Evaluator::outputs(const std::string& id) const
{
    const auto it = current_.find(id);
    if (it == current_.end()) throw RuntimeError("node '" + id + "' has not been evaluated");
    return memo_.at(it->second);
}

PortValuePtr Evaluator::value(const std::string& reference) const
{
    const auto [id, port] = splitReference(reference);
    const Outputs& out = outputs(id);
    const auto it = out.find(port.empty() ? defaultPort_.at(id) : port);
    if (it == out.end()) throw RuntimeError("node '" + id + "' did not produce output '" + reference + "'");
    return it->second;
}

std::uint64_t Evaluator::hashOf(const std::string& id) const { return current_.at(id); }

}  // namespace mgr
