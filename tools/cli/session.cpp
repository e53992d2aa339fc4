#include "tools/cli/session.h"

#include <iostream>

namespace mgr::cli {

std::unique_ptr<Session> Session::open(const SceneOptions& options)
{
    auto s = std::make_unique<Session>();
    s->scene = loadScene(options.scene, LoadOptions{.overrides = options.overrides, .edits = {}}, s->schemas);
    s->graph = Graph::build(s->scene);
    std::optional<std::filesystem::path> cache;
    if (!options.noCache) cache = options.cacheDir.empty() ? defaultCacheDir() : std::filesystem::path(options.cacheDir);
    s->evaluator = std::make_unique<Evaluator>(s->schemas, cache);
    return s;
}

void Session::evaluate(const std::vector<std::string>& targets)
{
    evaluator->check(scene, graph);
    evaluator->evaluate(scene, graph, targets);
    for (const auto& w : evaluator->warnings(scene, graph)) std::cerr << w << "\n";
}

int guarded(const std::function<int()>& body)
{
    try {
        return body();
    } catch (const SceneError& e) {
        std::cerr << e.format() << "\n";
        return 2;
    } catch (const IoError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 2;
    } catch (const RuntimeError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    } catch (const std::bad_alloc&) {
        std::cerr << "error: out of memory\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "internal error: " << e.what() << "\n";
        return 1;
    }
}

}  // namespace mgr::cli
