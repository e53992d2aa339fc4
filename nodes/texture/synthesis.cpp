// texture.synthesis: a tileable solid texture synthesized from one or two 2D exemplar images
// (the seed's Program 10; runtime/model/synthesis.h has the method).
#include <stdexcept>

#include "runtime/engine/node_context.h"
#include "runtime/io/image2d_io.h"
#include "runtime/model/synthesis.h"
#include "runtime/model/texture.h"
#include "runtime/model/volume.h"

namespace mgr {
namespace {

// Grey (1 or 2 channels: alpha dropped) or RGB (3 or 4), row 0 at the bottom as texture.file
// puts the image's top row at the top of q.
Exemplar exemplarOf(const Image2D& image)
{
    Exemplar e{image.width, image.height, image.channels >= 3 ? 3 : 1, {}};
    e.values.reserve(static_cast<size_t>(e.width) * static_cast<size_t>(e.height) * static_cast<size_t>(e.channels));
    const float scale = unitScale(image.scalar);
    for (int y = image.height - 1; y >= 0; --y)
        for (int x = 0; x < image.width; ++x)
            for (int c = 0; c < e.channels; ++c) e.values.push_back(std::clamp(static_cast<float>(image.at(x, y, c)) * scale, 0.0f, 1.0f));
    return e;
}

// The exemplar parameter `key` read, shrunk to `exemplar_size` and checked against the kernel
// and the levels; every problem is an error at its line naming the file.
Exemplar readExemplar(NodeContext& c, const std::string& key, const SynthesisParams& p)
{
    Exemplar original;
    try {
        original = exemplarOf(readImage2D(c.file(key)));
    } catch (const IoError& e) {
        throw c.error(key, e.what());
    }
    Exemplar e = shrinkExemplar(original, c.integer("exemplar_size"));
    try {
        checkExemplar(e, p);
    } catch (const std::invalid_argument& problem) {
        std::string why = problem.what();
        if (e.width != original.width || e.height != original.height)
            why += " (exemplar_size shrank it from " + std::to_string(original.width) + " x " + std::to_string(original.height) + " px)";
        throw c.error(key, "'" + c.text(key) + "': " + why);
    }
    return e;
}

SynthesisParams paramsOf(NodeContext& c)
{
    SynthesisParams p;
    p.size = c.integer("size");
    p.kernel = c.integer("kernel");
    p.levels = c.integer("levels");
    p.iterations = c.integer("iterations");
    p.components = c.integer("components");
    p.clusters = c.integer("clusters");
    p.probes = c.integer("probes");
    p.step = static_cast<float>(c.number("step"));
    p.update = c.text("update") == "centre" ? Update::Centre : Update::Patches;
    p.histogram = c.text("histogram") == "keep" ? Histogram::Keep : Histogram::Match;
    p.seed = static_cast<std::uint32_t>(c.param("seed").get<std::uint64_t>());
    p.blend.weight = static_cast<float>(c.number("blend"));
    p.blend.from = c.param("blend_range")[0].get<float>();
    p.blend.to = c.param("blend_range")[1].get<float>();
    p.wrap = *wrapFromName(c.text("wrap"));
    p.label = "texture " + c.id();
    return p;
}

Outputs evaluate(NodeContext& c)
{
    const SynthesisParams p = paramsOf(c);
    try {
        checkSynthesisParams(p);
    } catch (const std::invalid_argument& problem) {
        throw c.error("levels", problem.what());
    }
    std::vector<Exemplar> exemplars{readExemplar(c, "exemplar", p)};
    if (c.has("exemplar2")) exemplars.push_back(readExemplar(c, "exemplar2", p));
    if (exemplars.size() == 2 && exemplars[0].channels != exemplars[1].channels)
        for (Exemplar& e : exemplars) e = toRgb(e);  // a grey exemplar beside an RGB one
    SynthesisResult result = synthesize(exemplars, p);
    return {{"texture", std::make_shared<Texture3D>(std::move(result.texture))}};
}

const NodeRegistration registration{NodeTypeDef{
    .name = "texture.synthesis",
    .doc = "A tileable solid texture synthesized from a 2D exemplar image (or two, blended along p): every axis-aligned slice looks like the exemplar.",
    .inputs = {},
    .outputs = {{"texture", Texture3D::kType, "RGBA texels, one period in texture coordinates [0, 1]^3"}},
    .fileParams = {"exemplar", "exemplar2"},
    .cache = CachePolicy::Disk,
    .check = {},
    .evaluate = evaluate,
}};

}  // namespace
}  // namespace mgr
