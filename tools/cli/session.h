#pragma once
// What every scene command does first: load and check the scene, build its graph.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "runtime/engine/evaluator.h"

namespace mgr::cli {

struct SceneOptions {
    std::string scene;
    std::vector<std::string> overrides;  // --set
    std::string cacheDir;                // --cache; empty: the default
    bool noCache = false;                // --no-cache
};

struct Session {
    SchemaRegistry schemas;
    Scene scene;
    Graph graph;
    std::unique_ptr<Evaluator> evaluator;

    static std::unique_ptr<Session> open(const SceneOptions& options);
    // Checks and evaluates what `targets` need (everything when empty), then prints the
    // warnings of what was made to stderr.
    void evaluate(const std::vector<std::string>& targets = {});
};

// Runs `body`, printing errors the way the CLI contract says: SceneError -> stderr, exit 2;
// RuntimeError and anything else -> stderr, exit 1.
int guarded(const std::function<int()>& body);

}  // namespace mgr::cli
