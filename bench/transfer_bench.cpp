// 3D colour transfer's accuracy on real anatomy (issue: appearance part 2; docs/appearance.md).
// Colin27's T1 and its AAL labels are deformed by a known smooth field into a "patient"; the
// catalog is fitted independently on the atlas's labels and on the patient's; the atlas's T1
// is then transferred into the patient through the two catalogs, as the shader.rules source
// rule does it (target x2u, then the source object's u2x): X' = u2x_atlas(x2u_patient(x)). The
// known answer is X* = x + d(x), where the warp took the patient's voxel from. Per structure
// it prints the position error |X' - X*| (mm) and the intensity error |T1(X') - T1(X*)|
// against the no-model baseline |T1(x) - T1(X*)| (the atlas laid over the patient as it is);
// and the seam the seed admits (Fig. 93): the error next to the medial sheet (t < 0.15) against
// the rest, and how far apart the transferred points of neighbouring voxels on the two sides
// of a slab's sheet land beyond where they should. Prints numbers; asserts nothing.
// Usage: mgr_bench_transfer [DATA_DIR] [AMPLITUDE_MM WAVELENGTH_MM]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "runtime/engine/evaluator.h"
#include "runtime/model/catalog.h"

using namespace mgr;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

struct Structure {
    const char* name;
    int label;
    const char* kind;
};

// The project shows the caudate and putamen elsewhere; these are the others, and those two.
const std::vector<Structure> kStructures = {
    {"thalamus L", 77, "slab"}, {"pallidum L", 75, "slab"}, {"hippocampus L", 37, "tube"}, {"amygdala L", 41, "tube"},
    {"thalamus R", 78, "slab"}, {"caudate L", 71, "tube"},  {"putamen L", 73, "slab"},
};

// `like`: the patient's fits follow the atlas's (shape.medial's fit.like); else each stands alone.
std::string scene(const fs::path& data, double amplitude, double wavelength, bool like)
{
    std::ostringstream s;
    s << "mgr: 1\nnodes:\n"
      << "  t1: {type: image.volume, file: " << (data / "ch2better.nii.gz").string() << "}\n"
      << "  aal: {type: image.labels, file: " << (data / "aal.nii.gz").string() << ", table: " << (data / "aal.nii.txt").string() << "}\n"
      << "  wave: {type: image.field, wave: {over: aal, amplitude: " << amplitude << ", wavelength: " << wavelength << ", spacing: 3}}\n"
      << "  patient: {type: image.warp, volume: t1, labels: aal, field: wave}\n";
    std::string atlas, patient;
    for (const Structure& st : kStructures) {
        s << "  a" << st.label << ": {type: shape.medial, fit: {labels: aal, label: " << st.label << ", kind: " << st.kind << "}}\n";
        s << "  p" << st.label << ": {type: shape.medial, fit: {labels: patient.labels, label: " << st.label << ", kind: " << st.kind
          << (like ? ", like: a" + std::to_string(st.label) : "") << "}}\n";
        atlas += (atlas.empty() ? "a" : ", a") + std::to_string(st.label);
        patient += (patient.empty() ? "p" : ", p") + std::to_string(st.label);
    }
    s << "  atlas_catalog: {type: catalog.scene, shapes: [" << atlas << "], reference: aal}\n";
    s << "  patient_catalog: {type: catalog.scene, shapes: [" << patient << "], reference: patient.labels}\n";
    return s.str();
}

struct Sums {
    double position = 0, value = 0, baseline = 0;
    long n = 0;
    void add(double p, double v, double b) { position += p, value += v, baseline += b, ++n; }
};

glm::dvec3 displacement(const Field& f, const glm::dvec3& x) { return {f.sampleLinear(x, 0), f.sampleLinear(x, 1), f.sampleLinear(x, 2)}; }

void run(const fs::path& data, double amplitude, double wavelength, bool like)
{
    const fs::path file = fs::temp_directory_path() / "mgr-bench-transfer.yaml";
    std::ofstream(file) << scene(data, amplitude, wavelength, like);
    SchemaRegistry schemas;
    const Scene s = loadScene(file, {}, schemas);
    const Graph graph = Graph::build(s);
    Evaluator evaluator(schemas);
    const auto t0 = Clock::now();
    evaluator.evaluate(s, graph, {"atlas_catalog", "patient_catalog", "patient.volume"});
    std::printf("\nfield: amplitude %.1f mm, wavelength %.0f mm; the patient's fits %s; warp, 14 fits and 2 catalogs in %.1f s\n",
                amplitude, wavelength, like ? "like the atlas's (fit.like)" : "alone", std::chrono::duration<double>(Clock::now() - t0).count());
    const auto atlas = std::dynamic_pointer_cast<const Catalog>(evaluator.value("atlas_catalog.catalog"));
    const auto patient = std::dynamic_pointer_cast<const Catalog>(evaluator.value("patient_catalog.catalog"));
    const auto t1 = std::dynamic_pointer_cast<const Volume>(evaluator.value("t1.volume"));
    const auto labels = std::dynamic_pointer_cast<const Labels>(evaluator.value("patient.labels"));
    const auto field = std::dynamic_pointer_cast<const Field>(evaluator.value("wave.field"));
    std::printf("%-14s %6s %7s %8s %9s %9s %9s %8s %8s %9s\n", "structure", "voxels", "mm", "T1 err", "no model", "T1 std",
                "mm t<.15", "mm rest", "jump mm", "same-side");
    const Geometry& g = labels->geometry;
    for (size_t o = 0; o < kStructures.size(); ++o) {
        const int object = static_cast<int>(o) + 1, label = kStructures[o].label;
        Sums all, sheet, rest;
        double sum = 0, sum2 = 0;
        double jumpAcross = 0, jumpSame = 0;
        long across = 0, same = 0;
        auto transferred = [&](const glm::dvec3& x, Catalog::Sample& sample) {
            sample = patient->at(x);
            return glm::dvec3(atlas->toWorld(object, sample.u, sample.v, sample.t));
        };
        for (int k = 0; k < g.size.z; ++k)
            for (int j = 0; j < g.size.y; ++j)
                for (int i = 0; i < g.size.x; ++i) {
                    if (labels->at(labels->index(i, j, k)) != label) continue;
                    const glm::dvec3 x = g.indexToWorld({i, j, k});
                    Catalog::Sample sample;
                    const glm::dvec3 there = transferred(x, sample);
                    if (sample.object != object || sample.t > 1.0f) continue;
                    const glm::dvec3 truth = x + displacement(*field, x);
                    const double expected = t1->sampleLinear(truth);
                    const double p = glm::length(there - truth), v = std::abs(t1->sampleLinear(there) - expected),
                                 b = std::abs(t1->sampleLinear(x) - expected);
                    all.add(p, v, b);
                    (sample.t < 0.15f ? sheet : rest).add(p, v, b);
                    sum += expected, sum2 += expected * expected;
                    // Neighbours along +i, +j, +k in the same object: their transferred points
                    // should lie as far apart as their true points do.
                    for (int a = 0; a < 3; ++a) {
                        glm::ivec3 n(i, j, k);
                        n[a] += 1;
                        if (n[a] >= g.size[a] || labels->at(labels->index(n.x, n.y, n.z)) != label) continue;
                        const glm::dvec3 y = g.indexToWorld(n);
                        Catalog::Sample other;
                        const glm::dvec3 thereToo = transferred(y, other);
                        if (other.object != object || other.t > 1.0f) continue;
                        const double excess = glm::length(thereToo - there) - glm::length(y + displacement(*field, y) - truth);
                        const bool sides = std::string(kStructures[o].kind) == "slab" && (sample.v <= 0.5f) != (other.v <= 0.5f) &&
                                           sample.t < 0.3f && other.t < 0.3f;
                        (sides ? jumpAcross : jumpSame) += excess;
                        ++(sides ? across : same);
                    }
                }
        if (all.n == 0) {
            std::printf("%-14s no voxels\n", kStructures[o].name);
            continue;
        }
        const double mean = sum / all.n, sd = std::sqrt(std::max(0.0, sum2 / all.n - mean * mean));
        const auto avg = [](double total, long n) { return n ? total / n : NAN; };
        std::printf("%-14s %6ld %7.2f %8.1f %9.1f %9.1f %9.2f %8.2f %8.2f %9.2f\n", kStructures[o].name, all.n, all.position / all.n,
                    all.value / all.n, all.baseline / all.n, sd, avg(sheet.position, sheet.n), avg(rest.position, rest.n),
                    avg(jumpAcross, across), avg(jumpSame, same));
    }
    std::printf("mm: mean |X' - X*|; T1 err: mean |T1(X') - T1(X*)|; no model: mean |T1(x) - T1(X*)|; T1 std: of T1(X*) in the structure;\n"
                "mm t<.15 / rest: position error next to the medial locus and elsewhere; jump mm: mean excess distance between the\n"
                "transferred points of neighbouring voxels on the two sides of a slab's sheet (t < 0.3), same-side: of all other pairs.\n");
}

}  // namespace

int main(int argc, char** argv)
{
    const fs::path data = fs::absolute(argc > 1 ? fs::path(argv[1]) : fs::path(MGR_DATA_DIR) / "mricron");
    const double amplitude = argc > 3 ? std::atof(argv[2]) : 4.0, wavelength = argc > 3 ? std::atof(argv[3]) : 60.0;
    run(data, amplitude, wavelength, false);
    run(data, amplitude, wavelength, true);
    return 0;
}
