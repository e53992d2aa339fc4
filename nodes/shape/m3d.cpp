#include "nodes/shape/m3d.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <sstream>

#include "runtime/base/limits.h"
#include "runtime/base/paths.h"
#include "runtime/base/text.h"
#include "runtime/engine/scene_error.h"

namespace mgr {

namespace fs = std::filesystem;

namespace {

// The registry syntax: nested `name { ... }` blocks of `key = value;` lines, flattened to
// dotted keys ("model.figure[0].primitive[1][2].x").
std::map<std::string, std::string> readRegistry(const fs::path& file)
{
    checkRegularFile(file, kMaxTextFileBytes);
    std::ifstream in(file);
    if (!in) throw IoError("'" + file.string() + "': cannot open the model");
    std::map<std::string, std::string> values;
    std::vector<std::string> scope;
    std::string line;
    auto keyChar = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '[' || c == ']'; };
    auto isKey = [&](std::string_view k) { return !k.empty() && std::all_of(k.begin(), k.end(), keyChar); };
    auto blank = [](std::string_view rest) { rest = trim(rest); return rest.empty() || rest.rfind("//", 0) == 0; };
    for (int n = 1; std::getline(in, line); ++n) {
        const std::string_view text = trim(line);
        if (!text.empty() && text.back() == '{' && isKey(trim(text.substr(0, text.size() - 1)))) {
            scope.emplace_back(trim(text.substr(0, text.size() - 1)));
        } else if (text == "}") {
            if (scope.empty()) throw IoError(file.filename().string() + ":" + std::to_string(n) + ": '}' without '{'");
            scope.pop_back();
        } else if (!blank(text)) {
            // One or more `key = value;` pairs.
            std::string prefix;
            for (const auto& s : scope) prefix += s + ".";
            std::string_view rest = text;
            while (!blank(rest)) {
                const size_t eq = rest.find('='), end = rest.find(';');
                if (eq == std::string_view::npos || end == std::string_view::npos || end < eq || !isKey(trim(rest.substr(0, eq))))
                    throw IoError(file.filename().string() + ":" + std::to_string(n) + ": expected 'key = value;', 'name {' or '}'");
                values[prefix + std::string(trim(rest.substr(0, eq)))] = std::string(trim(rest.substr(eq + 1, end - eq - 1)));
                rest = rest.substr(end + 1);
            }
        }
        if (scope.size() > 64) throw IoError(file.filename().string() + ":" + std::to_string(n) + ": blocks nested deeper than 64");
    }
    if (!scope.empty()) throw IoError(file.filename().string() + ": '" + scope.back() + " {' is never closed");
    return values;
}

double number(const std::map<std::string, std::string>& values, const std::string& key, const fs::path& file)
{
    const auto it = values.find(key);
    if (it == values.end()) throw IoError(file.filename().string() + ": missing '" + key + "'");
    try {
        return std::stod(it->second);
    } catch (const std::exception&) {
        throw IoError(file.filename().string() + ": '" + key + "' is not a number: " + it->second);
    }
}

Spoke spokeOf(const std::map<std::string, std::string>& values, const std::string& atom, int k, const fs::path& file)
{
    const glm::vec3 tail(number(values, atom + "x", file), number(values, atom + "y", file), number(values, atom + "z", file));
    const std::string i = "[" + std::to_string(k) + "]";
    const glm::vec3 dir(number(values, atom + "ux" + i, file), number(values, atom + "uy" + i, file),
                        number(values, atom + "uz" + i, file));
    return {tail, tail + static_cast<float>(number(values, atom + "r" + i, file)) * glm::normalize(dir)};
}

// The model's end: every spoke of a degenerate row at the mean crest tip of the end row.
MedialRow tipRow(const std::vector<Spoke>& crests, size_t around, float u)
{
    glm::vec3 tip(0.0f);
    for (const auto& s : crests) tip += s.tip;
    tip /= static_cast<float>(crests.size());
    return {u, std::vector<Spoke>(around, Spoke{tip, tip})};
}

}  // namespace

MedialModel readM3d(const fs::path& file)
{
    const auto values = readRegistry(file);
    const std::string figure = "model.figure[0].";
    const double rowCount = number(values, figure + "numRows", file), columnCount = number(values, figure + "numColumns", file);
    // Checked as doubles: a cast of a count beyond an int is undefined.
    if (!(rowCount >= 1 && rowCount <= 10000 && columnCount >= 2 && columnCount <= 10000))
        throw IoError(file.filename().string() + ": MGR reads quad figures of 1 x 2 to 10000 x 10000 atoms");
    const int rows = static_cast<int>(rowCount), columns = static_cast<int>(columnCount);
    MedialModel model;
    model.kind = MedialKind::Slab;
    model.grid = {rows + 2, columns};
    if (const auto it = values.find(figure + "name"); it != values.end()) model.name = it->second;
    const size_t around = static_cast<size_t>(2 * columns + 2);
    std::vector<Spoke> firstCrests, lastCrests;
    for (int i = 0; i < rows; ++i) {
        auto atom = [&](int j) { return figure + "primitive[" + std::to_string(i) + "][" + std::to_string(j) + "]."; };
        MedialRow row;
        row.u = static_cast<float>(i + 1) / static_cast<float>(rows + 1);
        row.spokes.push_back(spokeOf(values, atom(0), 2, file));  // crest of the first atom: the seam, v = 0
        for (int j = 0; j < columns; ++j) row.spokes.push_back(spokeOf(values, atom(j), 0, file));
        row.spokes.push_back(spokeOf(values, atom(columns - 1), 2, file));  // v = 0.5
        for (int j = columns - 1; j >= 0; --j) row.spokes.push_back(spokeOf(values, atom(j), 1, file));
        if (i == 0) firstCrests = row.spokes;
        if (i == rows - 1) lastCrests = row.spokes;
        model.rows.push_back(std::move(row));
    }
    model.rows.insert(model.rows.begin(), tipRow(firstCrests, around, 0.0f));
    model.rows.push_back(tipRow(lastCrests, around, 1.0f));
    model.note = "read from " + file.filename().string();
    return model;
}

void writeM3d(const MedialModel& model, const fs::path& file)
{
    // Written rings must have MGR's slab layout of one crest spoke per edge: 2m + 2 spokes.
    const int s = model.spokesPerRow();
    if (model.kind != MedialKind::Slab || model.rows.size() < 3 || s % 2 != 0)
        throw IoError("'" + file.string() + "': only slab models with one crest spoke per edge are written as .m3d");
    const int columns = (s - 2) / 2, rows = static_cast<int>(model.rows.size()) - 2;
    std::ostringstream out;
    out << "model {\n    name = " << model.name << ";\n    figureCount = 1;\n    figure[0] {\n        name = " << model.name
        << ";\n        numRows = " << rows << ";\n        numColumns = " << columns << ";\n        type = QuadFigure;\n";
    for (int i = 0; i < rows; ++i) {
        const auto& ring = model.rows[static_cast<size_t>(i + 1)].spokes;
        for (int j = 0; j < columns; ++j) {
            const Spoke& top = ring[static_cast<size_t>(1 + j)];
            const Spoke& bottom = ring[static_cast<size_t>(s - 1 - j)];
            const bool edge = j == 0 || j == columns - 1;
            const Spoke& crest = ring[static_cast<size_t>(j == 0 ? 0 : columns + 1)];
            out << "        primitive[" << i << "][" << j << "] {\n            type = "
                << (edge ? "EndPrimitive" : "StandardPrimitive") << ";\n            x = " << top.tail.x
                << ";\n            y = " << top.tail.y << ";\n            z = " << top.tail.z << ";\n";
            const Spoke* spokes[3] = {&top, &bottom, &crest};
            for (int k = 0; k < (edge ? 3 : 2); ++k) {
                const glm::vec3 d = spokes[k]->tip - spokes[k]->tail;
                const float r = glm::length(d);
                const glm::vec3 u = r > 0 ? d / r : glm::vec3(0, 0, 1);
                out << "            ux[" << k << "] = " << u.x << ";\n            uy[" << k << "] = " << u.y
                    << ";\n            uz[" << k << "] = " << u.z << ";\n            r[" << k << "] = " << r << ";\n";
            }
            out << "        }\n";
        }
    }
    out << "    }\n}\n";
    writeFileAtomically(file, out.str());
}

}  // namespace mgr
