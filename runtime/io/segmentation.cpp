#include "runtime/io/segmentation.h"

#include <algorithm>
#include <set>
#include <sstream>

#include "runtime/engine/scene_error.h"

namespace mgr {
namespace fs = std::filesystem;

namespace {

constexpr int kMaxSegments = 10000;

std::string valueOf(const std::map<std::string, std::string>& keys, int n, const std::string& field)
{
    const auto found = keys.find("Segment" + std::to_string(n) + "_" + field);
    return found == keys.end() ? std::string() : found->second;
}

int parseInt(const std::string& text, const std::string& what)
{
    std::istringstream in(text);
    long long v = 0;
    if (!(in >> v) || !(in >> std::ws).eof() || v < 0 || v > 1000000000)
        throw IoError(what + " is '" + text + "', not a whole number from 0 to 10^9");
    return static_cast<int>(v);
}

glm::vec3 parseColor(const std::string& text, const std::string& what)
{
    std::istringstream in(text);
    glm::vec3 c;
    if (!(in >> c.r >> c.g >> c.b) || !(in >> std::ws).eof())
        throw IoError(what + " is '" + text + "', not three numbers (RGB in [0, 1])");
    return glm::clamp(c, 0.0f, 1.0f);
}

std::string segmentName(const Segment& s) { return "'" + s.name + "' (layer " + std::to_string(s.layer) + ")"; }

// Output values: each segment keeps its label value unless an earlier segment took it.
std::vector<int> mergedValues(const std::vector<Segment>& segments)
{
    std::set<int> used;
    int next = 1;
    for (const auto& s : segments) next = std::max(next, s.labelValue + 1);
    std::vector<int> values;
    for (const auto& s : segments) {
        const int v = used.count(s.labelValue) ? next++ : s.labelValue;
        used.insert(v);
        values.push_back(v);
    }
    return values;
}

LabelEntry entryOf(const Segment& s, int value)
{
    LabelEntry e;
    e.value = value;
    e.name = s.name;
    e.color = s.color ? glm::vec4(*s.color, 1.0f) : paletteColor(value);
    return e;
}

}  // namespace

std::vector<Segment> parseSegments(const std::map<std::string, std::string>& keys, const std::string& where)
{
    std::vector<Segment> segments;
    for (int n = 0; n < kMaxSegments; ++n) {
        const std::string prefix = "Segment" + std::to_string(n) + "_";
        const auto any = keys.lower_bound(prefix);
        if (any == keys.end() || any->first.compare(0, prefix.size(), prefix) != 0) break;
        const std::string what = where + ": " + prefix;
        Segment s;
        s.id = valueOf(keys, n, "ID");
        s.name = valueOf(keys, n, "Name");
        if (s.name.empty()) s.name = s.id.empty() ? "segment " + std::to_string(n) : s.id;
        if (const auto color = valueOf(keys, n, "Color"); !color.empty()) s.color = parseColor(color, what + "Color");
        if (const auto layer = valueOf(keys, n, "Layer"); !layer.empty()) s.layer = parseInt(layer, what + "Layer");
        if (const auto value = valueOf(keys, n, "LabelValue"); !value.empty())
            s.labelValue = parseInt(value, what + "LabelValue");
        if (s.labelValue == 0) throw IoError(what + "LabelValue is 0, which means 'no segment'");
        segments.push_back(std::move(s));
    }
    return segments;
}

Labels labelsFromSegments(const Volume& layers, const std::vector<Segment>& segments, std::optional<int> layer,
                          const std::string& where, std::vector<std::string>& overlaps)
{
    const int count = layers.components;
    if (layer && (*layer < 0 || *layer >= count))
        throw IoError(where + ": layer " + std::to_string(*layer) + " asked for; the file has " + std::to_string(count) +
                      (count == 1 ? " layer (0)" : " layers (0 to " + std::to_string(count - 1) + ")"));
    for (const auto& s : segments)
        if (s.layer >= count)
            throw IoError(where + ": segment " + segmentName(s) + " is in layer " + std::to_string(s.layer) +
                          ", and the file has " + std::to_string(count) + (count == 1 ? " layer" : " layers"));

    std::vector<Segment> chosen;
    for (const auto& s : segments)
        if (!layer || s.layer == *layer) chosen.push_back(s);
    const std::vector<int> values = layer ? std::vector<int>() : mergedValues(chosen);
    // (layer, stored value) -> index in `chosen`
    std::map<std::pair<int, int>, std::size_t> lookup;
    for (std::size_t i = 0; i < chosen.size(); ++i) lookup[{chosen[i].layer, chosen[i].labelValue}] = i;

    Labels labels;
    static_cast<Volume&>(labels) = Volume::allocate(layers.geometry, ScalarType::I32, 1);
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> overlapCounts;
    int nextFree = 1 + (values.empty() ? 0 : *std::max_element(values.begin(), values.end()));
    std::map<std::pair<int, int>, int> unnamed;  // values no segment names, in merged layers
    for (std::size_t i = 0; i < labels.voxelCount(); ++i) {
        int out = 0;
        std::optional<std::size_t> owner;
        for (int l = layer.value_or(0); l < (layer ? *layer + 1 : count); ++l) {
            const int stored = static_cast<int>(layers.at(i, l));
            if (stored == 0) continue;
            const auto found = lookup.find({l, stored});
            if (layer) out = stored;
            else if (found != lookup.end()) out = values[found->second];
            else {
                auto [it, fresh] = unnamed.try_emplace({l, stored}, nextFree);
                if (fresh) ++nextFree;
                out = it->second;
            }
            const std::optional<std::size_t> now = found == lookup.end() ? std::nullopt : std::optional(found->second);
            if (owner && now) ++overlapCounts[{*owner, *now}];
            owner = now;
        }
        labels.set(i, 0, out);
    }
    for (std::size_t i = 0; i < chosen.size(); ++i)
        labels.table.entries.push_back(entryOf(chosen[i], layer ? chosen[i].labelValue : values[i]));
    for (const auto& [key, value] : unnamed)
        labels.table.entries.push_back({value, "layer " + std::to_string(key.first) + " value " + std::to_string(key.second),
                                        paletteColor(value), std::nullopt});
    for (const auto& [pair, voxels] : overlapCounts)
        overlaps.push_back("segments " + segmentName(chosen[pair.first]) + " and " + segmentName(chosen[pair.second]) +
                           " overlap in " + std::to_string(voxels) + " voxels, which show the second; 'layer:' reads one layer alone");
    labels.computeRange();
    return labels;
}

std::map<std::string, std::string> segmentKeys(const Labels& labels)
{
    std::map<std::string, std::string> keys{
        {"Segmentation_MasterRepresentation", "Binary labelmap"},
        {"Segmentation_ContainedRepresentationNames", "Binary labelmap|"},
        {"Segmentation_ReferenceImageExtentOffset", "0 0 0"},
    };
    const glm::ivec3 size = labels.geometry.size;
    std::map<int, std::pair<glm::ivec3, glm::ivec3>> extents;
    for (int k = 0; k < size.z; ++k)
        for (int j = 0; j < size.y; ++j)
            for (int i = 0; i < size.x; ++i) {
                const int v = static_cast<int>(labels.at(labels.index(i, j, k)));
                if (v == 0) continue;
                auto [it, fresh] = extents.try_emplace(v, glm::ivec3(i, j, k), glm::ivec3(i, j, k));
                if (!fresh) {
                    it->second.first = glm::min(it->second.first, glm::ivec3(i, j, k));
                    it->second.second = glm::max(it->second.second, glm::ivec3(i, j, k));
                }
            }
    int n = 0;
    for (const auto& [value, box] : extents) {
        const std::string p = "Segment" + std::to_string(n++) + "_";
        const glm::vec4 c = labels.table.colorOf(value);
        std::ostringstream color, extent;
        color << c.r << " " << c.g << " " << c.b;
        extent << box.first.x << " " << box.second.x << " " << box.first.y << " " << box.second.y << " " << box.first.z
               << " " << box.second.z;
        keys[p + "ID"] = "Segment_" + std::to_string(value);
        keys[p + "Name"] = labels.table.nameOf(value);
        keys[p + "NameAutoGenerated"] = "0";
        keys[p + "Color"] = color.str();
        keys[p + "ColorAutoGenerated"] = "0";
        keys[p + "Extent"] = extent.str();
        keys[p + "Layer"] = "0";
        keys[p + "LabelValue"] = std::to_string(value);
        keys[p + "Tags"] = "|";
    }
    return keys;
}

bool isSegmentationFile(const fs::path& path)
{
    std::string name = path.filename().string();
    std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::tolower(c); });
    return name.size() > 9 && name.compare(name.size() - 9, 9, ".seg.nrrd") == 0;
}

}  // namespace mgr
