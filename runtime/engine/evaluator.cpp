#include "runtime/engine/evaluator.h"

#include <algorithm>
#include <chrono>
#include <new>
#include <set>

#include "runtime/base/hash.h"
#include "runtime/engine/node_context.h"
#include "runtime/engine/value_type.h"
#include "runtime/render/gpu_context.h"

namespace mgr {

namespace fs = std::filesystem;

namespace {
// Part of every hash: results of another MGR version are never reused from disk.
constexpr const char* kEvaluatorVersion = "mgr-eval-7 " MGR_VERSION;  // 7: a tube's ends half square to its last sections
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

namespace {
// A node's inputs, each edge's value given by `valueOf`.
template <class ValueOf> InputValues gatherInputs(const Graph& graph, const std::string& id, ValueOf valueOf)
{
    InputValues inputs;
    for (const Edge* e : graph.inputsOf(id)) {
        auto& slot = inputs[e->key];
        if (slot.size() <= e->index) slot.resize(e->index + 1);
        slot[e->index] = valueOf(*e);
    }
    return inputs;
}

void checkFiles(const NodeContext& context)
{
    for (const auto& key : context.node().def->fileParams) {
        if (!context.has(key)) continue;
        const fs::path file = context.file(key);
        std::error_code ec;
        if (!fs::exists(file, ec))
            throw context.error(key, "cannot find '" + context.text(key) + "' (looked for " + file.string() + ")");
    }
}
}  // namespace

GpuProvider Evaluator::gpuProvider()
{
    return [this] {
        if (!gpu_) gpu_ = GpuContext::shared();
        return gpu_;
    };
}

InputValues Evaluator::dryInputs(const Graph& graph, const std::string& id) const
{
    return gatherInputs(graph, id, [&](const Edge& e) -> PortValuePtr {
        const auto it = dry_.find(e.from);
        return it == dry_.end() ? nullptr : it->second.at(e.port);
    });
}

void Evaluator::dryRun(const Scene& scene, const Graph& graph)
{
    dry_.clear();
    for (const auto& id : graph.order()) {
        const NodeSpec& node = *scene.find(id);
        if (node.def->dryRun != DryRun::Evaluate) continue;
        NodeContext context(scene, node, schemas_, dryInputs(graph, id));
        dry_[id] = run(context);
    }
}

void Evaluator::check(const Scene& scene, const Graph& graph, EvalPart part)
{
    dryRun(scene, graph);
    for (const auto& id : graph.order()) {
        const NodeSpec& node = *scene.find(id);
        NodeContext context(scene, node, schemas_, dryInputs(graph, id));
        context.setGpu(gpuProvider());
        checkFiles(context);
        if (!node.def->check || (part == EvalPart::WithoutGl && needsGl(*node.def))) continue;
        try {
            node.def->check(context);
        } catch (const IoError& e) {
            throw context.error("", e.what());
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
    return std::any_of(def.outputs.begin(), def.outputs.end(),
                       [](const OutputDecl& o) { return valueType(o.type).madeOn == MadeOn::GlThread; });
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
        if (auto stored = loadFromDisk(node, hash)) {
            memo_[hash] = std::move(*stored);
            ++stats_.loaded;
            continue;
        }
        NodeContext context(scene, node, schemas_, gatherInputs(graph, id, [&](const Edge& e) { return outputs(e.from).at(e.port); }));
        context.setGpu(gpuProvider());
        const auto start = std::chrono::steady_clock::now();
        Outputs result = run(context);
        stats_.seconds[id] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        ++stats_.evaluated;
        if (disk_ && node.def->cache == CachePolicy::Disk) disk_->store(hash, result);
        memo_[hash] = std::move(result);
    }
    forget(scene);
}

std::optional<Outputs> Evaluator::loadFromDisk(const NodeSpec& node, std::uint64_t hash) const
{
    if (!disk_ || node.def->cache != CachePolicy::Disk) return std::nullopt;
    std::optional<Outputs> stored = disk_->load(hash);
    if (stored && node.def->restore) stored = node.def->restore(std::move(*stored));
    return stored;
}

// Forgets nodes that left the scene (renamed or deleted in the viewer), then results no node
// refers to any more (an edited parameter's old value), so neither keeps its data alive.
void Evaluator::forget(const Scene& scene)
{
    for (auto it = current_.begin(); it != current_.end();) it = scene.find(it->first) ? std::next(it) : current_.erase(it);
    for (auto it = defaultPort_.begin(); it != defaultPort_.end();)
        it = scene.find(it->first) ? std::next(it) : defaultPort_.erase(it);
    std::set<std::uint64_t> used;
    for (const auto& [id, h] : current_) used.insert(h);
    for (auto it = memo_.begin(); it != memo_.end();) it = used.count(it->first) ? std::next(it) : memo_.erase(it);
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

std::vector<std::string> Evaluator::warnings(const Scene& scene, const Graph& graph) const
{
    std::vector<std::string> out;
    for (const auto& id : graph.order()) {
        const auto at = current_.find(id);
        if (at == current_.end() || !memo_.count(at->second)) continue;
        std::set<std::string> said;
        for (const auto& [port, value] : memo_.at(at->second))
            for (const auto& w : value->warnings())
                if (said.insert(w).second) out.push_back(formatWarning(scene.find(id)->mark, id, w));
    }
    return out;
}

std::uint64_t Evaluator::hashOf(const std::string& id) const { return current_.at(id); }

}  // namespace mgr
