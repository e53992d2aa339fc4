#include "runtime/io/label_table.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "runtime/base/limits.h"
#include "runtime/engine/scene_error.h"

namespace mgr {

namespace fs = std::filesystem;

namespace {

bool isNumber(const std::string& s, double& out)
{
    char* end = nullptr;
    out = std::strtod(s.c_str(), &end);
    return !s.empty() && *end == '\0';
}

// A whole number an int holds (a cast of anything else is undefined).
bool wholeInt(double v, int& out)
{
    if (!(v >= -2147483648.0 && v <= 2147483647.0) || v != std::floor(v)) return false;
    out = static_cast<int>(v);
    return true;
}

glm::vec4 colorFrom(const std::vector<double>& rgba)
{
    // 0-255 when any channel exceeds 1, else 0-1 (Slicer writes both).
    double scale = 1.0;
    for (double c : rgba)
        if (c > 1.0) scale = 1.0 / 255.0;
    glm::vec4 color(1.0f);
    for (size_t i = 0; i < rgba.size() && i < 4; ++i) color[static_cast<int>(i)] = static_cast<float>(rgba[i] * scale);
    if (rgba.size() < 4) color.a = 1.0f;
    return color;
}

// ITK-SNAP: IDX R G B A VIS MSH "LABEL"
bool parseItkSnap(const std::string& line, LabelEntry& e)
{
    const size_t open = line.find('"');
    const size_t close = line.rfind('"');
    if (open == std::string::npos || close <= open) return false;
    std::istringstream in(line.substr(0, open));
    double value, r, g, b, a;
    if (!(in >> value >> r >> g >> b >> a) || !wholeInt(value, e.value)) return false;
    e.name = line.substr(open + 1, close - open - 1);
    e.color = glm::vec4(r / 255.0, g / 255.0, b / 255.0, a);
    return true;
}

LabelEntry parseLine(const std::string& line, const fs::path& path, int lineNumber)
{
    LabelEntry e;
    if (parseItkSnap(line, e)) return e;
    std::istringstream in(line);
    std::vector<std::string> words;
    for (std::string w; in >> w;) words.push_back(w);
    double value = 0;
    if (words.size() < 2 || !isNumber(words[0], value) || !wholeInt(value, e.value))
        throw IoError("'" + path.string() + "':" + std::to_string(lineNumber) +
                      ": expected 'value name [code | r g b [a]]'");
    e.name = words[1];
    e.color = paletteColor(e.value);
    std::vector<double> numbers;
    for (size_t i = 2; i < words.size(); ++i) {
        double x = 0;
        if (!isNumber(words[i], x))
            throw IoError("'" + path.string() + "':" + std::to_string(lineNumber) + ": '" + words[i] + "' is not a number");
        numbers.push_back(x);
    }
    if (numbers.size() == 1) {
        int code = 0;
        if (!wholeInt(numbers[0], code))
            throw IoError("'" + path.string() + "':" + std::to_string(lineNumber) + ": the code must be a whole number");
        e.code = code;
    } else if (numbers.size() >= 3) e.color = colorFrom(numbers);
    else if (!numbers.empty())
        throw IoError("'" + path.string() + "':" + std::to_string(lineNumber) + ": expected one code or 3-4 color values");
    return e;
}

}  // namespace

bool isColorLutFile(const fs::path& path) { return path.extension() == ".lut"; }

LabelTable readLabelTable(const fs::path& path)
{
    checkRegularFile(path, kMaxTextFileBytes);
    std::ifstream in(path);
    if (!in) throw IoError("'" + path.string() + "': cannot open the label table");
    LabelTable table;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        if (const size_t hash = line.find('#'); hash != std::string::npos && line.find('"') == std::string::npos)
            line.erase(hash);
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        LabelEntry e = parseLine(line, path, number);
        if (table.find(e.value))
            throw IoError("'" + path.string() + "':" + std::to_string(number) + ": label " + std::to_string(e.value) +
                          " is listed twice");
        table.entries.push_back(std::move(e));
    }
    if (table.entries.empty()) throw IoError("'" + path.string() + "': the label table is empty");
    return table;
}

ColorLut readColorLut(const fs::path& path)
{
    // mricron's .lut: 768 bytes, planar: 256 reds, then 256 greens, then 256 blues (docs/data.md).
    checkRegularFile(path, kMaxTextFileBytes);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw IoError("'" + path.string() + "': cannot open the color table");
    unsigned char bytes[768];
    in.read(reinterpret_cast<char*>(bytes), sizeof bytes);
    const auto got = in.gcount();
    in.get();
    if (got != 768 || !in.eof())
        throw IoError("'" + path.string() + "': a .lut color table has exactly 768 bytes (256 x RGB)");
    ColorLut lut;
    for (int i = 0; i < 256; ++i) lut[static_cast<size_t>(i)] = glm::vec3(bytes[i], bytes[256 + i], bytes[512 + i]) / 255.0f;
    return lut;
}

void applyLut(LabelTable& table, const ColorLut& lut)
{
    for (auto& e : table.entries)
        if (e.value > 0 && e.value < 256) e.color = glm::vec4(lut[static_cast<size_t>(e.value)], 1.0f);
}

}  // namespace mgr
