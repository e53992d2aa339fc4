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
    for (int k = 0; k < g.size.z; ++k)
        for (int j = 0; j < g.size.y; ++j)
            for (int i = 0; i < g.size.x; ++i) {
                const std::size_t n = grey.index(i, j, k);
                const double level = std::clamp((grey.at(n) - w.center) / w.width + 0.5, 0.0, 1.0);
                glm::dvec3 tint(1.0);
                if (labels) {
                    const double label = labels->sampleNearest(g.indexToWorld({i, j, k}));  // NaN off the labels' grid
                    const int value = std::isnan(label) ? 0 : static_cast<int>(label);
                    if (value > 0) tint = glm::mix(glm::dvec3(1.0), glm::dvec3(labels->table.colorOf(value)), strength);
                }
                for (int ch = 0; ch < 3; ++ch) rgb[3 * n + static_cast<std::size_t>(ch)] = static_cast<std::uint8_t>(std::lround(255.0 * level * tint[ch]));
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
