// compositor.tiles: several views in one frame, row by row (a four-up layout).
#include <algorithm>

#include "runtime/engine/node_context.h"
#include "runtime/render/frame.h"

namespace mgr {
namespace {

class Tiles : public FrameSource {
public:
    std::vector<std::shared_ptr<const FrameSource>> views;
    int columns = 2, gap = 2;

    std::string describe() const override { return std::to_string(views.size()) + " views in " + std::to_string(columns) + " columns"; }
    Bounds bounds() const override { return views.front()->bounds(); }  // the first (3D) view's
    bool deferred() const override
    {
        return std::any_of(views.begin(), views.end(), [](const auto& v) { return v->deferred(); });
    }
    Frame render(const FrameRequest& request) const override;
    std::optional<glm::dvec3> worldAt(glm::dvec2 pixel, glm::ivec2 size) const override;
    std::optional<SliceDrag> sliceAt(glm::dvec2 pixel, glm::ivec2 size) const override;

private:
    int rows() const { return (static_cast<int>(views.size()) + columns - 1) / columns; }
    glm::ivec2 tileSize(glm::ivec2 size) const
    {
        return glm::max(glm::ivec2((size.x - gap * (columns - 1)) / columns, (size.y - gap * (rows() - 1)) / rows()), glm::ivec2(1));
    }
    glm::ivec2 origin(int tile, glm::ivec2 size) const  // top-left pixel
    {
        const glm::ivec2 t = tileSize(size);
        return {(tile % columns) * (t.x + gap), (tile / columns) * (t.y + gap)};
    }
    // The tile under a pixel and the pixel in it, or -1.
    int tileAt(glm::dvec2 pixel, glm::ivec2 size, glm::dvec2& local) const
    {
        for (int k = 0; k < static_cast<int>(views.size()); ++k) {
            local = pixel - glm::dvec2(origin(k, size));
            const glm::ivec2 t = tileSize(size);
            if (local.x >= 0 && local.y >= 0 && local.x < t.x && local.y < t.y) return k;
        }
        return -1;
    }
};

Frame Tiles::render(const FrameRequest& request) const
{
    Frame out;
    out.size = request.size;
    const glm::vec4 bg = request.background;
    out.rgba.resize(static_cast<size_t>(request.size.x) * static_cast<size_t>(request.size.y) * 4);
    for (size_t i = 0; i < out.rgba.size(); i += 4)
        for (int c = 0; c < 4; ++c) out.rgba[i + static_cast<size_t>(c)] = c < 3 ? bg[c] * bg.a : bg.a;
    out.depth.assign(out.rgba.size() / 4, 1.0f);
    FrameRequest r = request;
    r.size = tileSize(request.size);
    for (int k = 0; k < static_cast<int>(views.size()); ++k) {
        const Frame tile = views[static_cast<size_t>(k)]->render(r);
        const glm::ivec2 o = origin(k, request.size);
        for (int y = 0; y < tile.size.y && o.y + y < out.size.y; ++y)
            for (int x = 0; x < tile.size.x && o.x + x < out.size.x; ++x) {
                const size_t from = static_cast<size_t>(y * tile.size.x + x), to = static_cast<size_t>((o.y + y) * out.size.x + o.x + x);
                std::copy_n(&tile.rgba[4 * from], 4, &out.rgba[4 * to]);
                out.depth[to] = tile.depth[from];
            }
    }
    return out;
}

std::optional<glm::dvec3> Tiles::worldAt(glm::dvec2 pixel, glm::ivec2 size) const
{
    glm::dvec2 local;
    const int k = tileAt(pixel, size, local);
    return k < 0 ? std::nullopt : views[static_cast<size_t>(k)]->worldAt(local, tileSize(size));
}

std::optional<SliceDrag> Tiles::sliceAt(glm::dvec2 pixel, glm::ivec2 size) const
{
    glm::dvec2 local;
    const int k = tileAt(pixel, size, local);
    return k < 0 ? std::nullopt : views[static_cast<size_t>(k)]->sliceAt(local, tileSize(size));
}

Outputs evaluate(NodeContext& c)
{
    auto t = std::make_shared<Tiles>();
    for (size_t i = 0; i < c.inputCount("views"); ++i) {
        auto v = std::dynamic_pointer_cast<const FrameSource>(c.input("views", i));
        if (!v) throw RuntimeError("node '" + c.id() + "': views." + std::to_string(i) + " is not a view");
        t->views.push_back(v);
    }
    t->columns = std::min(c.integer("columns"), static_cast<int>(t->views.size()));
    t->gap = c.integer("gap");
    return {{"frame", t}};
}

const NodeRegistration registration{NodeTypeDef{
    .name = "compositor.tiles",
    .doc = "Several views in one frame, row by row: Slicer's four-up of a 3D view and three slice views.",
    .inputs = {{"views", {FrameSource::kType}, Arity::Many}},
    .outputs = {{"frame", FrameSource::kType, "renders every view into its tile"}},
    .fileParams = {},
    .cache = CachePolicy::Memory,
    .check = {},
    .evaluate = evaluate,
}};

}  // namespace
}  // namespace mgr
