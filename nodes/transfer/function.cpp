// transfer.function: control points (and optionally a mricron colour table) made into a lookup
// table the tf1d fragment samples.
#include <algorithm>
#include <cstring>

#include "runtime/io/label_table.h"
#include "runtime/engine/node_context.h"
#include "runtime/model/volume.h"

namespace mgr {
namespace {

struct ControlPoint {
    double value;
    glm::vec4 rgba;
};

std::vector<ControlPoint> readPoints(const NodeContext& c, bool withLut)
{
    const Json& rows = c.param("points");
    std::vector<ControlPoint> points;
    for (size_t i = 0; i < rows.size(); ++i) {
        const Json& r = rows[i];
        const std::string field = "points." + std::to_string(i);
        if (!(r.size() == 5 || (withLut && r.size() == 2)))
            throw c.error(field, withLut ? "expected [value, opacity] or [value, r, g, b, opacity]"
                                         : "expected [value, red, green, blue, opacity]");
        ControlPoint p{r[0].get<double>(), glm::vec4(0.0f)};
        for (size_t k = 1; k < r.size(); ++k) {
            const double x = r[k].get<double>();
            if (x < 0 || x > 1) throw c.error(field, "colours and opacity are in [0, 1], got " + r[k].dump());
            p.rgba[static_cast<int>(r.size() == 2 ? 3 : k - 1)] = static_cast<float>(x);
        }
        if (!points.empty() && p.value <= points.back().value)
            throw c.error(field, "values must increase: " + r[0].dump() + " follows " + rows[i - 1][0].dump());
        points.push_back(p);
    }
    return points;
}

glm::vec4 interpolate(const std::vector<ControlPoint>& points, double value)
{
    if (value <= points.front().value) return points.front().rgba;
    for (size_t i = 1; i < points.size(); ++i)
        if (value <= points[i].value) {
            const double f = (value - points[i - 1].value) / (points[i].value - points[i - 1].value);
            return glm::mix(points[i - 1].rgba, points[i].rgba, static_cast<float>(f));
        }
    return points.back().rgba;
}

// `mgr validate` finds bad points without building the table.
void check(NodeContext& c) { readPoints(c, c.has("lut")); }

Outputs evaluate(NodeContext& c)
{
    const bool withLut = c.has("lut");
    const auto points = readPoints(c, withLut);
    ColorLut lut{};
    if (withLut) {
        try {
            lut = readColorLut(c.file("lut"));
        } catch (const IoError& e) {
            throw c.error("lut", e.what());
        }
    }
    auto table = std::make_shared<Image2D>();
    table->width = c.integer("samples");
    table->height = 1;
    table->channels = 4;
    table->scalar = ScalarType::F32;
    table->domain = ValueRange{points.front().value, points.back().value};
    table->data.resize(static_cast<size_t>(table->width) * 4 * sizeof(float));
    auto* out = reinterpret_cast<float*>(table->data.data());
    for (int i = 0; i < table->width; ++i) {
        const double u = static_cast<double>(i) / (table->width - 1);
        const double value = table->domain->min + u * (table->domain->max - table->domain->min);
        glm::vec4 rgba = interpolate(points, value);
        if (withLut) rgba = glm::vec4(lut[static_cast<size_t>(std::lround(u * 255))], rgba.a);
        std::memcpy(out + 4 * i, &rgba, sizeof rgba);
    }
    return {{"table", table}};
}

const NodeRegistration registration{NodeTypeDef{
    .name = "transfer.function",
    .doc = "A 1D transfer function table over data values.",
    .inputs = {},
    .outputs = {{"table", Image2D::kType, "RGBA float, one row; domain = the points' value range"}},
    .fileParams = {"lut"},
    .cache = CachePolicy::Memory,
    .check = check,
    .evaluate = evaluate,
}};

}  // namespace
}  // namespace mgr
