// The scene catalog's x2u build: one object and eight objects on a 256^3 grid, with the peak
// memory it adds. Prints numbers; asserts nothing. Usage: mgr_bench_catalog [repeats [objects]]
// (with `objects`, 1 or 8, only that case runs: for profiling one of them).
#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "runtime/engine/evaluator.h"

using namespace mgr;
using Clock = std::chrono::steady_clock;

namespace {

// kB from /proc/self/status: VmRSS now, VmHWM the peak so far.
long statusKb(const char* key)
{
    std::ifstream in("/proc/self/status");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind(key, 0) == 0) return std::stol(line.substr(line.find(':') + 1));
    return 0;
}

// A 256^3 grid of 1 mm; one big ellipsoid, or eight smaller ones in its octants.
std::string scene(int objects)
{
    std::ostringstream s;
    s << "mgr: 1\nnodes:\n";
    std::string shapes;
    for (int o = 0; o < objects; ++o) {
        const double r = objects == 1 ? 1.0 : 0.45;
        const int x = objects == 1 ? 0 : (o & 1 ? 64 : -64), y = objects == 1 ? 0 : (o & 2 ? 64 : -64),
                  z = objects == 1 ? 0 : (o & 4 ? 64 : -64);
        s << "  p" << o << ": {type: image.phantom, kind: ellipsoid, size: [256, 256, 256], spacing: [1, 1, 1],"
          << " ellipsoid: {center: [" << x << ", " << y << ", " << z << "], radii: [" << 90 * r << ", " << 60 * r << ", "
          << 40 * r << "]}}\n";
        s << "  m" << o << ": {type: shape.medial, fit: {labels: p" << o << ".labels, kind: slab, grid: [10, 6]}}\n";
        shapes += (o ? ", m" : "m") + std::to_string(o);
    }
    s << "  catalog: {type: catalog.scene, shapes: [" << shapes << "], reference: p0.labels}\n";
    return s.str();
}

void run(int objects, int repeats)
{
    const std::string file = "/tmp/mgr-bench-catalog.yaml";
    std::ofstream(file) << scene(objects);
    SchemaRegistry schemas;
    const Scene s = loadScene(file, {}, schemas);
    const Graph graph = Graph::build(s);
    double best = 1e30;
    long extraKb = 0;
    for (int r = 0; r < repeats; ++r) {
        Evaluator evaluator(schemas);
        std::vector<std::string> shapes;
        for (int o = 0; o < objects; ++o) shapes.push_back("m" + std::to_string(o));
        evaluator.evaluate(s, graph, shapes);  // phantoms and fits, untimed
        const long before = statusKb("VmRSS:");
        const auto t0 = Clock::now();
        evaluator.evaluate(s, graph, {"catalog"});
        best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
        extraKb = std::max(extraKb, statusKb("VmHWM:") - before);
    }
    std::printf("x2u + u2x, %d object%s on 256^3: %.3f s (best of %d); peak memory added %.0f MiB\n", objects,
                objects == 1 ? "" : "s", best, repeats, extraKb / 1024.0);
}

}  // namespace

int main(int argc, char** argv)
{
    const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
    const int only = argc > 2 ? std::atoi(argv[2]) : 0;
    if (only != 8) run(1, repeats);
    if (only != 1) run(8, repeats);
    return 0;
}
