// Runtime benchmarks: volume loading speed, and validating and evaluating a 200-node scene.
// Prints numbers; asserts nothing. Usage: mgr_bench_runtime [repeats]
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "runtime/engine/evaluator.h"
#include "runtime/io/volume_io.h"

using namespace mgr;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double msSince(Clock::time_point start)
{
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Best of `repeats`: the least disturbed run says most about the code.
template <class F> double bestMs(int repeats, F&& body)
{
    double best = 1e300;
    for (int i = 0; i < repeats; ++i) {
        const auto start = Clock::now();
        body();
        best = std::min(best, msSince(start));
    }
    return best;
}

void benchLoad(const fs::path& file, int repeats)
{
    if (!fs::exists(file)) {
        std::cout << "load " << file.filename().string() << ": skipped (run tools/fetch-data.sh)\n";
        return;
    }
    std::size_t bytes = 0;
    const double ms = bestMs(repeats, [&] { bytes = readVolume(file).data.size(); });
    const double fileMb = static_cast<double>(fs::file_size(file)) / 1e6;
    std::cout << std::fixed << std::setprecision(1) << "load " << file.filename().string() << ": " << ms << " ms, "
              << bytes / 1e6 / (ms / 1e3) << " MB/s of voxels (" << bytes / 1e6 << " MB), " << fileMb / (ms / 1e3)
              << " MB/s of file (" << fileMb << " MB)\n";
}

// One phantom and 199 segmentations of it in chains of ten: wide and deep enough to exercise
// ordering, hashing and memoization.
std::string generatedScene(int nodes)
{
    std::ostringstream s;
    s << "mgr: 1\nnodes:\n  phantom: {type: image.phantom, kind: ellipsoid, size: [48, 48, 48]}\n";
    for (int i = 1; i < nodes; ++i) {
        const std::string source = i % 10 == 1 ? "phantom.intensity" : "s" + std::to_string(i - 1);
        s << "  s" << i << ": {type: image.segment, source: " << source << ", threshold: [" << (i % 10 == 1 ? -500 : 1)
          << ", 5000], label: 1}\n";
    }
    return s.str();
}

void benchScene(int nodes, int repeats)
{
    const fs::path file = fs::temp_directory_path() / "mgr-bench-scene.yaml";
    std::ofstream(file) << generatedScene(nodes);
    SchemaRegistry schemas;
    Scene scene;
    Graph graph;
    const double validate = bestMs(repeats, [&] {
        scene = loadScene(file, {}, schemas);
        graph = Graph::build(scene);
        Evaluator(schemas).check(scene, graph);
    });
    double cold = 0, warm = 0;
    {
        Evaluator evaluator(schemas);
        cold = bestMs(1, [&] { evaluator.evaluate(scene, graph); });
        warm = bestMs(repeats, [&] { evaluator.evaluate(scene, graph); });
        std::cout << std::fixed << std::setprecision(2) << nodes << "-node scene: validate " << validate
                  << " ms, evaluate " << cold << " ms (" << evaluator.stats().evaluated << " evaluations), re-evaluate "
                  << "unchanged " << warm << " ms (" << cold / warm << "x faster)\n";
    }
    fs::remove(file);
}

}  // namespace

int main(int argc, char** argv)
{
    const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
    std::cout << "MGR runtime benchmark, best of " << repeats << "\n";
    benchLoad(fs::path(MGR_DATA_DIR) / "mricron" / "ch2better.nii.gz", repeats);
    benchLoad(fs::path(MGR_DATA_DIR) / "cranium" / "ct.nrrd", repeats);
    benchScene(200, repeats);
    return 0;
}
