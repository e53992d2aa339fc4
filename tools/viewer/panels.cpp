#include "tools/viewer/panels.h"

#include <imgui.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace mgr::viewer {

namespace {

float asFloat(const Json& v, float fallback = 0.0f) { return v.is_number() ? v.get<float>() : fallback; }

std::vector<float> asFloats(const Json& v, int size)
{
    std::vector<float> out(static_cast<size_t>(size), 0.0f);
    if (size == 4) out[3] = 1.0f;
    if (v.is_array())
        for (size_t i = 0; i < v.size() && i < out.size(); ++i) out[i] = asFloat(v[i]);
    return out;
}

Json toJson(const std::vector<float>& values, size_t size)
{
    Json out = Json::array();
    for (size_t i = 0; i < size; ++i) out.push_back(values[i]);
    return out;
}

// A slider where the schema bounds both ends, else a drag field with its speed from the value.
bool numberWidget(const Control& c, Json& value)
{
    float v = asFloat(value);
    bool changed = false;
    if (c.min && c.max) {
        const ImGuiSliderFlags flags = c.logScale ? ImGuiSliderFlags_Logarithmic : ImGuiSliderFlags_None;
        changed = ImGui::SliderFloat(c.key.c_str(), &v, static_cast<float>(*c.min), static_cast<float>(*c.max), "%.4g", flags);
    } else {
        const float speed = std::max(std::abs(v) * 0.01f, 0.01f);
        const float lo = c.min ? static_cast<float>(*c.min) : -FLT_MAX, hi = c.max ? static_cast<float>(*c.max) : FLT_MAX;
        changed = ImGui::DragFloat(c.key.c_str(), &v, speed, lo, hi, "%.4g");
    }
    if (changed) value = v;
    return changed;
}

bool integerWidget(const Control& c, Json& value)
{
    int v = value.is_number() ? value.get<int>() : 0;
    bool changed = false;
    if (c.min && c.max && *c.max - *c.min <= 10000)
        changed = ImGui::SliderInt(c.key.c_str(), &v, static_cast<int>(*c.min), static_cast<int>(*c.max));
    else
        changed = ImGui::DragInt(c.key.c_str(), &v, 1.0f, c.min ? static_cast<int>(*c.min) : INT_MIN,
                                 c.max ? static_cast<int>(*c.max) : INT_MAX);
    if (changed) value = v;
    return changed;
}

bool choiceWidget(const Control& c, Json& value)
{
    const std::string current = value.is_string() ? value.get<std::string>() : value.is_null() ? "" : value.dump();
    bool changed = false;
    if (ImGui::BeginCombo(c.key.c_str(), current.empty() ? "(none)" : current.c_str())) {
        for (const auto& o : c.options) {
            if (ImGui::Selectable(o.c_str(), o == current) && o != current) {
                value = o;
                changed = true;
            }
        }
        ImGui::EndCombo();
    }
    return changed;
}

bool colorWidget(const Control& c, Json& value)
{
    std::vector<float> v = asFloats(value, c.size);
    const bool changed = c.size == 4 ? ImGui::ColorEdit4(c.key.c_str(), v.data()) : ImGui::ColorEdit3(c.key.c_str(), v.data());
    if (changed) value = toJson(v, static_cast<size_t>(c.size));
    return changed;
}

bool vectorWidget(const Control& c, Json& value)
{
    std::vector<float> v = asFloats(value, c.size);
    const float speed = 0.01f * std::max({1.0f, std::abs(v[0]), std::abs(v[1])});
    const bool changed = ImGui::DragScalarN(c.key.c_str(), ImGuiDataType_Float, v.data(), c.size, speed);
    if (changed) value = toJson(v, static_cast<size_t>(c.size));
    return changed;
}

// The seed's "rigid error" control: translate in mm, rotate in degrees.
bool transformWidget(const Control& c, Json& value)
{
    if (!value.is_object()) value = Json::object();
    std::vector<float> t = asFloats(value.value("translate", Json::array({0, 0, 0})), 3);
    std::vector<float> r = asFloats(value.value("rotate", Json::array({0, 0, 0})), 3);
    ImGui::PushID(c.key.c_str());
    ImGui::TextUnformatted(c.key.c_str());
    bool changed = ImGui::DragFloat3("translate (mm)", t.data(), 0.25f);
    changed |= ImGui::SliderFloat3("rotate (deg)", r.data(), -180.0f, 180.0f, "%.1f");
    if (ImGui::SmallButton("reset")) {
        t = {0, 0, 0};
        r = {0, 0, 0};
        changed = true;
    }
    ImGui::PopID();
    if (changed) {  // the rest (a center) stays as written
        value["translate"] = toJson(t, 3);
        value["rotate"] = toJson(r, 3);
    }
    return changed;
}

// Text (file paths above all) shown whole where it fits, else its end: the file name matters
// more than the folders it is in. The full text is in the tooltip.
bool textWidget(const Control& c, const Json& value)
{
    const std::string text = value.is_string() ? value.get<std::string>() : value.dump();
    const float width = ImGui::CalcItemWidth();
    const std::string shown = elideStart(text, width, [](const std::string& s) { return ImGui::CalcTextSize(s.c_str()).x; });
    ImGui::LabelText(c.key.c_str(), "%s", shown.c_str());
    if (shown != text && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text.c_str());
    return false;
}

bool widget(const NodeControls& node, const Control& c, Json& value, const HistogramLookup& histograms)
{
    switch (c.kind) {
    case ControlKind::Number: return numberWidget(c, value);
    case ControlKind::Integer: return integerWidget(c, value);
    case ControlKind::Toggle: {
        bool v = value.is_boolean() && value.get<bool>();
        if (!ImGui::Checkbox(c.key.c_str(), &v)) return false;
        value = v;
        return true;
    }
    case ControlKind::Choice: return choiceWidget(c, value);
    case ControlKind::Color: return colorWidget(c, value);
    case ControlKind::Vector: return vectorWidget(c, value);
    case ControlKind::Curve: return curveEditor(node.id + "." + c.key, value, histograms ? histograms(node.id) : nullptr);
    case ControlKind::Transform: return transformWidget(c, value);
    case ControlKind::Text: return textWidget(c, value);
    }
    return false;
}

}  // namespace

std::string elideStart(const std::string& text, float width, const std::function<float(const std::string&)>& measure)
{
    if (measure(text) <= width) return text;
    const std::string dots = "...";
    std::size_t cut = 0;
    while (cut < text.size() && measure(dots + text.substr(cut)) > width) {
        ++cut;
        while (cut < text.size() && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) ++cut;  // whole UTF-8 characters
    }
    return dots + text.substr(cut);
}

std::vector<Edit> drawControls(const std::vector<NodeControls>& nodes, const std::map<std::string, Json>& edits,
                               const HistogramLookup& histograms)
{
    std::vector<Edit> out;
    for (const auto& node : nodes) {
        if (node.controls.empty()) continue;
        const std::string title = node.id + "  (" + node.type + ")###" + node.id;
        // Open at first: what is most often tuned (curves such as transfer functions, fragments' parameters).
        const bool tuned = std::any_of(node.controls.begin(), node.controls.end(), [](const Control& c) {
            return c.kind == ControlKind::Curve || c.key.rfind("params.", 0) == 0;
        });
        if (!ImGui::CollapsingHeader(title.c_str(), tuned ? ImGuiTreeNodeFlags_DefaultOpen : 0)) continue;
        ImGui::PushID(node.id.c_str());
        for (const auto& c : node.controls) {
            const std::string key = node.id + "." + c.key;
            const auto edited = edits.find(key);
            Json value = edited != edits.end() ? edited->second : c.value;
            if (widget(node, c, value, histograms)) out.push_back({key, value});
            if (!c.doc.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", c.doc.c_str());
        }
        ImGui::PopID();
    }
    return out;
}

namespace {

struct CurveView {
    ImVec2 origin, size;
    float lo, hi, top;  // value range and opacity range shown
    ImVec2 toScreen(float value, float alpha) const
    {
        return {origin.x + (value - lo) / (hi - lo) * size.x, origin.y + size.y - alpha / top * size.y};
    }
    void fromScreen(ImVec2 p, float& value, float& alpha) const
    {
        value = lo + (p.x - origin.x) / size.x * (hi - lo);
        alpha = std::clamp((origin.y + size.y - p.y) / size.y * top, 0.0f, 1.0f);
    }
};

// Rows [value, r, g, b, a] (or [value, a]): value first, opacity last.
float rowValue(const Json& row) { return asFloat(row[0]); }
float rowAlpha(const Json& row) { return asFloat(row[row.size() - 1]); }
ImU32 rowColor(const Json& row)
{
    if (row.size() < 5) return IM_COL32(200, 200, 200, 255);
    return ImGui::ColorConvertFloat4ToU32({asFloat(row[1]), asFloat(row[2]), asFloat(row[3]), 1.0f});
}

}  // namespace

const std::vector<std::string>& transferPresets()
{
    static const std::vector<std::string> names{"CT bone", "CT soft tissue", "MR"};
    return names;
}

Json transferPreset(const std::string& name, std::size_t rowSize, double lo, double hi)
{
    // value, r, g, b, opacity; MR's values are fractions of the data's range.
    static const std::map<std::string, std::vector<std::array<double, 5>>> table{
        {"CT bone", {{-1000, 0, 0, 0, 0}, {150, 0.55, 0.25, 0.15, 0}, {300, 0.9, 0.82, 0.7, 0.15}, {1200, 1, 1, 0.95, 0.8}, {3000, 1, 1, 1, 0.9}}},
        {"CT soft tissue", {{-1000, 0, 0, 0, 0}, {-120, 0.6, 0.4, 0.3, 0}, {40, 0.85, 0.5, 0.4, 0.12}, {90, 0.95, 0.8, 0.7, 0.3}, {400, 1, 1, 1, 0.5}}},
        {"MR", {{0, 0, 0, 0, 0}, {0.15, 0.3, 0.3, 0.35, 0}, {0.5, 0.8, 0.75, 0.7, 0.25}, {1, 1, 1, 1, 0.6}}},
    };
    Json rows = Json::array();
    const auto found = table.find(name);
    if (found == table.end()) return rows;
    for (const auto& p : found->second) {
        const double value = name == "MR" ? lo + p[0] * (hi - lo) : p[0];
        Json row = Json::array({value});
        if (rowSize >= 5)
            for (int k = 1; k <= 3; ++k) row.push_back(p[static_cast<std::size_t>(k)]);
        row.push_back(p[4]);
        rows.push_back(row);
    }
    return rows;
}

std::vector<double> axisTicks(double lo, double hi, int count)
{
    std::vector<double> ticks;
    if (!(hi > lo) || count < 1) return ticks;
    const double raw = (hi - lo) / count;
    const double decade = std::pow(10.0, std::floor(std::log10(raw)));
    double step = decade;
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * decade >= raw) {
            step = m * decade;
            break;
        }
    for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9 * step; t += step) ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
    return ticks;
}

namespace {

// The data's histogram behind the curve, each bin's height the log of its count.
void drawHistogram(ImDrawList* draw, const CurveView& view, const ValueHistogram& h)
{
    const double most = *std::max_element(h.counts.begin(), h.counts.end());
    if (most <= 0) return;
    const double width = (h.hi - h.lo) / static_cast<double>(h.counts.size());
    for (std::size_t b = 0; b < h.counts.size(); ++b) {
        if (h.counts[b] <= 0) continue;
        const float height = static_cast<float>(std::log1p(h.counts[b]) / std::log1p(most));
        const ImVec2 a = view.toScreen(static_cast<float>(h.lo + width * b), height * view.top);
        const ImVec2 z = view.toScreen(static_cast<float>(h.lo + width * (b + 1)), 0.0f);
        draw->AddRectFilled({a.x, a.y}, {std::max(z.x, a.x + 1.0f), z.y}, IM_COL32(70, 75, 95, 255));
    }
}

// Round values under the curve, with ticks.
void drawAxis(ImDrawList* draw, const CurveView& view)
{
    char label[32];
    for (double t : axisTicks(view.lo, view.hi)) {
        const ImVec2 p = view.toScreen(static_cast<float>(t), 0.0f);
        draw->AddLine(p, {p.x, p.y + 4}, IM_COL32(200, 200, 200, 255));
        std::snprintf(label, sizeof label, "%g", t);
        const float w = ImGui::CalcTextSize(label).x;
        draw->AddText({std::clamp(p.x - w / 2, view.origin.x, view.origin.x + view.size.x - w), p.y + 5}, IM_COL32(200, 200, 200, 255), label);
    }
}

}  // namespace

bool curveEditor(const std::string& id, Json& points, const ValueHistogram* histogram)
{
    if (!points.is_array() || points.empty()) return false;
    static std::map<std::string, int> selected;  // per curve
    static std::map<std::string, CurveView> frozen;  // the axes stay put while a point is dragged
    int& sel = selected[id];
    ImGui::PushID(id.c_str());
    ImGui::TextUnformatted(id.c_str());
    float lo = rowValue(points.front()), hi = rowValue(points.back());
    for (const auto& row : points) lo = std::min(lo, rowValue(row)), hi = std::max(hi, rowValue(row));
    if (histogram) lo = std::min(lo, static_cast<float>(histogram->lo)), hi = std::max(hi, static_cast<float>(histogram->hi));
    const float pad = std::max((hi - lo) * 0.05f, 1.0f);
    CurveView view{ImGui::GetCursorScreenPos(), {std::max(ImGui::GetContentRegionAvail().x, 120.0f), 140.0f}, lo - pad, hi + pad, 1.0f};
    const bool dragging = ImGui::IsMouseDown(ImGuiMouseButton_Left) && frozen.count(id);
    if (dragging) view = frozen[id];
    ImGui::InvisibleButton("curve", view.size, ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
    const bool curveHovered = ImGui::IsItemHovered(), curveActive = ImGui::IsItemActive(), curveActivated = ImGui::IsItemActivated();
    const bool curveRightClicked = ImGui::IsItemClicked(ImGuiMouseButton_Right);
    ImGui::Dummy({view.size.x, ImGui::GetTextLineHeight() + 6});  // room for the axis' values
    ImDrawList* draw = ImGui::GetWindowDrawList();
    draw->AddRectFilled(view.origin, {view.origin.x + view.size.x, view.origin.y + view.size.y}, IM_COL32(30, 30, 34, 255));
    if (histogram) drawHistogram(draw, view, *histogram);
    drawAxis(draw, view);
    for (size_t k = 0; k + 1 < points.size(); ++k) {
        const ImVec2 a = view.toScreen(rowValue(points[k]), rowAlpha(points[k]));
        const ImVec2 b = view.toScreen(rowValue(points[k + 1]), rowAlpha(points[k + 1]));
        const float floor = view.origin.y + view.size.y;
        draw->AddQuadFilled(a, b, {b.x, floor}, {a.x, floor}, (rowColor(points[k]) & 0x00ffffff) | 0x60000000);
        draw->AddLine(a, b, IM_COL32(230, 230, 230, 255), 1.5f);
    }
    bool changed = false;
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    int hover = -1;
    for (size_t k = 0; k < points.size(); ++k) {
        const ImVec2 p = view.toScreen(rowValue(points[k]), rowAlpha(points[k]));
        const float dx = p.x - mouse.x, dy = p.y - mouse.y;
        if (dx * dx + dy * dy < 49.0f) hover = static_cast<int>(k);
        draw->AddCircleFilled(p, static_cast<int>(k) == sel ? 6.0f : 4.5f, rowColor(points[k]));
        draw->AddCircle(p, static_cast<int>(k) == sel ? 6.0f : 4.5f, IM_COL32(255, 255, 255, 255));
    }
    if (curveActivated && hover >= 0) sel = hover, frozen[id] = view;
    if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) frozen.erase(id);
    if (curveActive && frozen.count(id) && sel >= 0 && sel < static_cast<int>(points.size())) {
        float value = 0, alpha = 0;
        view.fromScreen(mouse, value, alpha);
        // Points stay in order: a point moves between its neighbours.
        const float left = sel > 0 ? rowValue(points[sel - 1]) : -FLT_MAX;
        const float right = sel + 1 < static_cast<int>(points.size()) ? rowValue(points[sel + 1]) : FLT_MAX;
        Json& row = points[sel];
        row[0] = std::clamp(value, left, right);
        row[row.size() - 1] = alpha;
        changed = true;
    }
    if (curveHovered && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left) && hover < 0) {
        float value = 0, alpha = 0;
        view.fromScreen(mouse, value, alpha);
        size_t at = 0;
        while (at < points.size() && rowValue(points[at]) < value) ++at;
        Json row = points[std::min(at, points.size() - 1)];
        row[0] = value;
        row[row.size() - 1] = alpha;
        points.insert(points.begin() + static_cast<std::ptrdiff_t>(at), row);
        sel = static_cast<int>(at);
        changed = true;
    }
    if (curveRightClicked && hover >= 0 && points.size() > 2) {
        points.erase(points.begin() + hover);
        sel = std::min(sel, static_cast<int>(points.size()) - 1);
        changed = true;
    }
    if (sel >= 0 && sel < static_cast<int>(points.size()) && points[sel].size() >= 5) {
        float rgb[3] = {asFloat(points[sel][1]), asFloat(points[sel][2]), asFloat(points[sel][3])};
        if (ImGui::ColorEdit3("point colour", rgb)) {
            for (int k = 0; k < 3; ++k) points[sel][k + 1] = rgb[k];
            changed = true;
        }
        ImGui::Text("point %d: value %.1f, opacity %.3f", sel, rowValue(points[sel]), rowAlpha(points[sel]));
    }
    if (histogram) ImGui::TextDisabled("histogram of %s (log counts)", histogram->source.c_str());
    if (ImGui::BeginCombo("preset", "choose...")) {
        for (const auto& name : transferPresets())
            if (ImGui::Selectable(name.c_str())) {
                const double dataLo = histogram ? histogram->lo : lo, dataHi = histogram ? histogram->hi : hi;
                points = transferPreset(name, points[0].size(), dataLo, dataHi);
                sel = 0;
                changed = true;
            }
        ImGui::EndCombo();
    }
    ImGui::PopID();
    return changed;
}

}  // namespace mgr::viewer
