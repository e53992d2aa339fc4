#pragma once
// Runs a Graph: evaluates nodes in order, memoized by content hash, optionally backed by the
// disk cache. A node whose parameters, inputs and files are unchanged is not evaluated again.
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "runtime/engine/disk_cache.h"
#include "runtime/engine/graph.h"
#include "runtime/engine/node_context.h"

namespace mgr {

struct EvalStats {
    int evaluated = 0;  // evaluate() calls
    int reused = 0;     // found in memory
    int loaded = 0;     // found in the disk cache
    std::map<std::string, double> seconds;  // node id -> how long its last evaluate() took
};

// Which nodes an evaluate() call runs. GL nodes (those that output frames: compositors) must
// run on the thread that owns the GL context; the rest may run on a worker (the viewer does).
enum class EvalPart { All, WithoutGl };
bool needsGl(const NodeTypeDef& def);

class Evaluator {
public:
    // No cache dir: memory only.
    explicit Evaluator(const SchemaRegistry& schemas, std::optional<std::filesystem::path> cacheDir = std::nullopt);

    // The dry pass: runs the graph without its data, evaluating only the types that run dry
    // (DryRun::Evaluate: fragments, whose data inputs are then null). Reads no data file.
    void dryRun(const Scene& scene, const Graph& graph);
    // A node's inputs from the last dry pass (null where the producer does not run dry).
    InputValues dryInputs(const Graph& graph, const std::string& id) const;
    // The checks `mgr validate` runs after a dry pass: files exist, headers are sane, and each
    // compositor compiles the program it will run from the dry pass's fragments. WithoutGl
    // leaves out GL nodes' checks.
    void check(const Scene& scene, const Graph& graph, EvalPart part = EvalPart::All);

    // Evaluates what `targets` need (everything when empty). WithoutGl skips GL nodes and what
    // depends on them; a later All call then finds the rest in memory.
    void evaluate(const Scene& scene, const Graph& graph, const std::vector<std::string>& targets = {},
                  EvalPart part = EvalPart::All);

    const Outputs& outputs(const std::string& id) const;
    // The warnings of the values the last evaluations of this scene made ("file:line:col:
    // warning: node 'id': ..."), in graph order.
    std::vector<std::string> warnings(const Scene& scene, const Graph& graph) const;
    // "id" (its first output) or "id.port".
    PortValuePtr value(const std::string& reference) const;
    std::uint64_t hashOf(const std::string& id) const;

    const EvalStats& stats() const { return stats_; }
    void resetStats() { stats_ = {}; }
    std::size_t memoSize() const { return memo_.size(); }  // results kept in memory

    // What GL nodes are given: the GL context this evaluator found or made at its first GL node.
    GpuProvider gpuProvider();

private:
    std::uint64_t nodeHash(const Scene& scene, const NodeSpec& node, const Graph& graph) const;
    Outputs run(NodeContext& context) const;
    std::optional<Outputs> loadFromDisk(const NodeSpec& node, std::uint64_t hash) const;
    void forget(const Scene& scene);

    const SchemaRegistry& schemas_;
    std::optional<DiskCache> disk_;
    std::unordered_map<std::uint64_t, Outputs> memo_;
    std::map<std::string, std::uint64_t> current_;  // node id -> hash, for the last scene
    std::map<std::string, std::string> defaultPort_;  // node id -> the output a bare reference means
    std::map<std::string, Outputs> dry_;              // the last dry pass's outputs, by node id
    std::shared_ptr<GpuContext> gpu_;
    EvalStats stats_;
};

// The files a node names (its fileParams that are set), resolved.
std::vector<std::filesystem::path> nodeFiles(const Scene& scene, const NodeSpec& node, const SchemaRegistry& schemas);

}  // namespace mgr
