// image.colorize: a grey volume painted into a colour one (RGB, 8 bits per channel), the
// colour atlas colour transfer reads (the seed took its colours from the Visible Human's
// cryosections, L4098-4170; Debian ships no such volume): each voxel's windowed grey times
// its label's colour, mixed toward white by `strength`, so the structures are told apart by
// hue while the grey keeps the image's detail.
#include <algorithm>
#include <cmath>

#include "runtime/engine/node_context.h"
#include "runtime/model/volume.h"

namespace mgr {
namespace {

Window windowOf(NodeContext& c, const Volume& v)
{
    if (c.has("window")) return {c.number("window.center"), c.number("window.width")};
    if (v.window) return *v.window;
    const double lo = v.range.empty() ? 0.0 : v.range[0].min, hi = v.range.empty() ? 1.0 : v.range[0].max;
    return {0.5 * (lo + hi), std::max(hi - lo, 1e-9)};
}

// Each label value's tint, indexed by value (0 and values absent from the grid: white).
std::vector<glm::dvec3> tintsOf(const Labels& labels, double strength)
{
    double top = labels.range.empty() ? 0.0 : std::max(0.0, labels.range[0].max);
    for (const LabelEntry& e : labels.table.entries) top = std::max(top, static_cast<double>(e.value));
    std::vector<glm::dvec3> tints(static_cast<std::size_t>(top) + 1, glm::dvec3(1.0));
    for (std::size_t value = 1; value < tints.size(); ++value)
        tints[value] = glm::mix(glm::dvec3(1.0), glm::dvec3(labels.table.colorOf(static_cast<int>(value))), strength);
    return tints;
}

Outputs evaluate(NodeContext& c)
{
    const auto& grey = c.inputAs<Volume>("volume");
    if (grey.components != 1) throw c.error("volume", "colorizing a " + std::to_string(grey.components) + "-component volume (it takes a grey one)");
    const Labels* labels = c.has("labels") ? &c.inputAs<Labels>("labels") : nullptr;
    const Window w = windowOf(c, grey);
    const double strength = c.number("strength");
    auto out = std::make_shared<Volume>(Volume::allocate(grey.geometry, ScalarType::U8, 3));
    const Geometry& g = grey.geometry;
    auto* rgb = out->as<std::uint8_t>();
    const std::vector<float> level = grey.floats();
    const std::vector<glm::dvec3> tints = labels ? tintsOf(*labels, strength) : std::vector<glm::dvec3>{};
    // The labels' index of grey voxel (i, j, k) is base + i dx + j dy + k dz: both grids are affine.
    const glm::dvec3 base = labels ? labels->geometry.worldToIndex(g.indexToWorld({0, 0, 0})) : glm::dvec3(0.0);
    glm::dvec3 axis[3];
    for (int a = 0; a < 3; ++a)
        axis[a] = labels ? labels->geometry.worldToIndex(g.indexToWorld(glm::dvec3(a == 0, a == 1, a == 2))) - base : glm::dvec3(0.0);
    for (int k = 0; k < g.size.z; ++k)
        for (int j = 0; j < g.size.y; ++j)
            for (int i = 0; i < g.size.x; ++i) {
                const std::size_t n = grey.index(i, j, k);
                const double value = std::clamp((level[n] - w.center) / w.width + 0.5, 0.0, 1.0);
                glm::dvec3 tint(1.0);
                if (labels) {
                    const glm::dvec3 at = base + double(i) * axis[0] + double(j) * axis[1] + double(k) * axis[2];
                    if (labels->containsIndex(at)) {  // nearest; off the labels' grid is no label
                        const glm::ivec3 m = glm::clamp(glm::ivec3(glm::round(at)), glm::ivec3(0), labels->geometry.size - 1);
                        const int label = static_cast<int>(labels->at(labels->index(m.x, m.y, m.z)));
                        if (label > 0 && static_cast<std::size_t>(label) < tints.size()) tint = tints[static_cast<std::size_t>(label)];
                    }
                }
                for (int ch = 0; ch < 3; ++ch) rgb[3 * n + static_cast<std::size_t>(ch)] = static_cast<std::uint8_t>(std::lround(255.0 * value * tint[ch]));
            }
    out->window = Window{127.5, 255.0};  // the channels as they are: 0 black, 255 full
    out->computeRange();
    return {{"volume", out}};
}

const NodeRegistration registration{NodeTypeDef{
    .name = "image.colorize",
    .doc = "A grey volume painted into an RGB one by its labels' colours: a colour atlas for colour transfer.",
    .inputs = {{"volume", {Volume::kType}, Arity::One}, {"labels", {Labels::kType}, Arity::Optional}},
    .outputs = {{"volume", Volume::kType, "RGB, 8 bits per channel, on the grey volume's grid"}},
    .fileParams = {},
    .cache = CachePolicy::Disk,
    .check = {},
    .evaluate = evaluate,
}};

}  // namespace
}  // namespace mgr
