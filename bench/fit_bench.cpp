// Medial fits on real anatomy and on the project's phantoms: for each structure the fit time,
// the two-sided surface distance, the folded share of the boundary and of the map, Dice and
// the round trip; and the medial locus's length and total turning (mm, degrees) at the grid and
// with twice its rows (docs/medial.md). Prints numbers; asserts nothing.
// Usage: mgr_bench_fit [DATA_DIR] [NAME_FILTER]
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "nodes/shape/fit_quality.h"
#include "nodes/shape/medial_fit.h"
#include "runtime/io/volume_io.h"

using namespace mgr;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

struct Case {
    const char* name;
    const char* file;  // under data/mricron
    int label;
    MedialKind kind;
    int rows, columns, spokes;
    int side = 0;  // -1: keep world x < 0 only, +1: x > 0 only (a bilateral label's one hemisphere)
};

const std::vector<Case> kCases = {
    {"AAL caudate L (71)", "aal.nii.gz", 71, MedialKind::Tube, 0, 0, 0},
    {"AAL putamen L (73)", "aal.nii.gz", 73, MedialKind::Slab, 0, 0, 0},
    {"AAL hippocampus L (37)", "aal.nii.gz", 37, MedialKind::Tube, 0, 0, 0},
    {"AAL hippocampus R (38)", "aal.nii.gz", 38, MedialKind::Tube, 0, 0, 0},
    {"AAL thalamus L (77)", "aal.nii.gz", 77, MedialKind::Slab, 0, 0, 0},
    {"AAL amygdala L (41)", "aal.nii.gz", 41, MedialKind::Tube, 0, 0, 0},
    {"AAL pallidum L (75)", "aal.nii.gz", 75, MedialKind::Slab, 0, 0, 0},
    {"JHU body of corpus callosum (4)", "JHU-WhiteMatter-labels-1mm.nii.gz", 4, MedialKind::Slab, 0, 0, 0},
    {"JHU cingulum 36 (\"_L\", at right)", "JHU-WhiteMatter-labels-1mm.nii.gz", 36, MedialKind::Tube, 0, 0, 0},
    {"JHU genu of corpus callosum (3)", "JHU-WhiteMatter-labels-1mm.nii.gz", 3, MedialKind::Slab, 0, 0, 0},
    {"HO precentral gyrus (7), x > 0", "HarvardOxford-cort-maxprob-thr0-1mm.nii.gz", 7, MedialKind::Slab, 0, 0, 0, 1},
    {"HO Heschl's gyrus (45), x > 0", "HarvardOxford-cort-maxprob-thr0-1mm.nii.gz", 45, MedialKind::Tube, 0, 0, 0, 1},
    {"HO sup. temporal post. (10), x < 0", "HarvardOxford-cort-maxprob-thr0-1mm.nii.gz", 10, MedialKind::Slab, 0, 0, 0, -1},
    {"HO parahippocampal ant. (34), x > 0", "HarvardOxford-cort-maxprob-thr0-1mm.nii.gz", 34, MedialKind::Slab, 0, 0, 0, 1},
    // Structures no test or earlier table used (docs/medial.md, checked on data not tuned for).
    {"AAL parahippocampal R (40), tube", "aal.nii.gz", 40, MedialKind::Tube, 0, 0, 0},
    {"AAL amygdala R (42)", "aal.nii.gz", 42, MedialKind::Tube, 0, 0, 0},
    {"AAL caudate R (72)", "aal.nii.gz", 72, MedialKind::Tube, 0, 0, 0},
    {"AAL calcarine L (43)", "aal.nii.gz", 43, MedialKind::Slab, 0, 0, 0},
    {"AAL putamen R (74)", "aal.nii.gz", 74, MedialKind::Slab, 0, 0, 0},
    {"AAL pallidum R (76)", "aal.nii.gz", 76, MedialKind::Slab, 0, 0, 0},
    {"AAL thalamus R (78)", "aal.nii.gz", 78, MedialKind::Slab, 0, 0, 0},
    {"JHU middle cerebellar peduncle (1)", "JHU-WhiteMatter-labels-1mm.nii.gz", 1, MedialKind::Slab, 0, 0, 0},
    {"JHU splenium of corpus callosum (5)", "JHU-WhiteMatter-labels-1mm.nii.gz", 5, MedialKind::Slab, 0, 0, 0},
    {"JHU ant. limb int. capsule \"L\" (18)", "JHU-WhiteMatter-labels-1mm.nii.gz", 18, MedialKind::Slab, 0, 0, 0},
    {"JHU fornix (6)", "JHU-WhiteMatter-labels-1mm.nii.gz", 6, MedialKind::Tube, 0, 0, 0},
    {"JHU corticospinal \"R\" (7)", "JHU-WhiteMatter-labels-1mm.nii.gz", 7, MedialKind::Tube, 0, 0, 0},
    {"JHU corticospinal \"L\" (8)", "JHU-WhiteMatter-labels-1mm.nii.gz", 8, MedialKind::Tube, 0, 0, 0},
    {"JHU cingulum \"R\" (35)", "JHU-WhiteMatter-labels-1mm.nii.gz", 35, MedialKind::Tube, 0, 0, 0},
    {"JHU sup. long. fasciculus \"R\" (41)", "JHU-WhiteMatter-labels-1mm.nii.gz", 41, MedialKind::Tube, 0, 0, 0},
};

double ms(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }

}  // namespace

int main(int argc, char** argv)
{
    const fs::path data = argc > 1 ? fs::path(argv[1]) : fs::path(MGR_DATA_DIR) / "mricron";
    const std::string filter = argc > 2 ? argv[2] : "";
    std::printf("%-36s %-10s %7s %6s %6s %6s %7s %7s %6s %6s %6s %6s %5s %5s\n", "structure", "model", "fit ms", "mean", "p95", "max",
                "fold%", "mapf%", "Dice", "trip%", "len", "len2x", "turn", "tu2x");
    std::string loaded;
    Labels labels;
    for (const Case& c : kCases) {
        if (!filter.empty() && std::string(c.name).find(filter) == std::string::npos) continue;
        if (loaded != c.file) {
            static_cast<Volume&>(labels) = readVolume(data / c.file);
            loaded = c.file;
        }
        Labels one = labels;
        if (c.side != 0)
            for (int k = 0; k < one.geometry.size.z; ++k)
                for (int j = 0; j < one.geometry.size.y; ++j)
                    for (int i = 0; i < one.geometry.size.x; ++i)
                        if (one.geometry.indexToWorld({i, j, k}).x * c.side < 0) one.set(one.index(i, j, k), 0, 0);
        const FitRequest request{c.kind, c.rows, c.columns, c.spokes};  // 0: sized from the object
        const auto t0 = Clock::now();
        MedialModel model;
        try {
            model = fitMedial(LabelField(one, c.label), request);
        } catch (const std::exception& e) {
            std::printf("%-34s failed: %s\n", c.name, e.what());
            continue;
        }
        const auto t1 = Clock::now();
        const FitQuality q = measureQuality(model, one, c.label);
        char kind[32];
        if (c.kind == MedialKind::Tube) std::snprintf(kind, sizeof kind, "tube %dx%d", model.grid.x, model.spokesPerRow());
        else std::snprintf(kind, sizeof kind, "slab %dx%d", model.grid.x, model.grid.y);
        const double measured = ms(t1, Clock::now());
        // The medial locus with twice the rows: a smooth one keeps its length and turning.
        const FitRequest finer{c.kind, 2 * model.grid.x, model.grid.y, c.kind == MedialKind::Tube ? model.spokesPerRow() : 0};
        const CurveMeasure curve = medialCurves(model), fine = medialCurves(fitMedial(LabelField(one, c.label), finer));
        std::printf("%-36s %-10s %7.0f %6.2f %6.2f %6.2f %7.3f %7.3f %6.3f %6.1f %6.0f %6.0f %5.0f %5.0f   (measured in %.0f ms)\n", c.name,
                    kind, ms(t0, t1), q.mean, q.p95, q.max, 100 * q.folded, 100 * q.mapFolds, q.dice, 100 * q.roundTrip,
                    curve.length, fine.length, curve.turning, fine.turning, measured);
        std::fflush(stdout);
    }
    return 0;
}
