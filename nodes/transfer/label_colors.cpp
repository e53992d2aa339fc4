// transfer.label_colors: a label table as a colour lookup, one texel per label value.
#include <algorithm>
#include <cstring>

#include "runtime/engine/node_context.h"
#include "runtime/model/volume.h"

namespace mgr {
namespace {

glm::vec4 override(const NodeContext& c, int value, glm::vec4 color)
{
    if (!c.has("colors")) return color;
    const Json& colors = c.param("colors");
    const auto it = colors.find(std::to_string(value));
    if (it == colors.end()) return color;
    for (size_t i = 0; i < it->size(); ++i) color[static_cast<int>(i)] = (*it)[i].get<float>();
    return color;
}

Outputs evaluate(NodeContext& c)
{
    const auto& labels = c.inputAs<Labels>("labels");
    const int largest = labels.range.empty() ? 0 : static_cast<int>(labels.range[0].max);
    if (largest > 65535) throw c.error("labels", "label values above 65535 do not fit a colour table");
    const auto hide = c.param("hide").get<std::vector<int>>();
    const float opacity = static_cast<float>(c.number("opacity"));
    auto table = std::make_shared<Image2D>();
    table->width = largest + 1;
    table->height = 1;
    table->channels = 4;
    table->scalar = ScalarType::F32;
    table->data.resize(static_cast<size_t>(table->width) * 4 * sizeof(float));
    auto* out = reinterpret_cast<float*>(table->data.data());
    for (int v = 1; v <= largest; ++v) {
        glm::vec4 color = override(c, v, glm::vec4(glm::vec3(labels.table.colorOf(v)), 1.0f));
        color.a *= std::find(hide.begin(), hide.end(), v) == hide.end() ? opacity : 0.0f;
        std::memcpy(out + 4 * v, &color, sizeof color);
    }
    return {{"colors", table}};
}

const NodeRegistration registration{NodeTypeDef{
    .name = "transfer.label_colors",
    .doc = "A label table as a colour lookup for label_color.",
    .inputs = {{"labels", {Labels::kType}, Arity::One}},
    .outputs = {{"colors", Image2D::kType, "RGBA float, one texel per label value"}},
    .fileParams = {},
    .cache = CachePolicy::Memory,
    .check = {},
    .evaluate = evaluate,
}};

}  // namespace
}  // namespace mgr
