#include "tools/cli/commands.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "runtime/io/image2d_io.h"
#include "runtime/io/label_table.h"
#include "runtime/io/mesh_io.h"
#include "runtime/base/paths.h"
#include "runtime/io/volume_io.h"
#include "runtime/base/text.h"
#include "runtime/render/output.h"
#include "runtime/engine/value_type.h"

namespace mgr::cli {

namespace fs = std::filesystem;

namespace {

std::string countText(std::size_t n, const char* noun)
{
    return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

std::string directionText(const glm::dmat3& d)
{
    // One index axis per group: the world direction of i, then j, then k.
    return vec3Text(d[0], " ") + " / " + vec3Text(d[1], " ") + " / " + vec3Text(d[2], " ");
}

void printGeometry(std::ostream& out, const Geometry& g)
{
    out << "dimensions: " << g.size.x << " x " << g.size.y << " x " << g.size.z << "\n"
        << "spacing:    " << vec3Text(g.spacing) << " mm\n"
        << "origin:     " << vec3Text(g.origin, ", ") << " mm (LPS)\n"
        << "direction:  " << directionText(g.direction) << "\n";
}

void printVolume(std::ostream& out, const Volume& v)
{
    printGeometry(out, v.geometry);
    out << "type:       " << scalarName(v.scalar) << ", " << v.components << " component" << (v.components > 1 ? "s" : "")
        << "\n";
    for (std::size_t c = 0; c < v.range.size(); ++c)
        out << (v.range.size() > 1 ? "range[" + std::to_string(c) + "]:   " : std::string("range:      "))
            << v.range[c].min << " .. " << v.range[c].max << (v.units.empty() ? "" : " " + v.units) << "\n";
    if (v.window) out << "window:     center " << v.window->center << ", width " << v.window->width << "\n";
    out << "memory:     " << formatBytes(static_cast<double>(v.data.size())) << "\n";
}

void printTable(std::ostream& out, const LabelTable& table, std::size_t limit)
{
    out << "labels:     " << table.entries.size() << "\n";
    for (std::size_t i = 0; i < table.entries.size() && i < limit; ++i) {
        const auto& e = table.entries[i];
        out << "  " << std::setw(5) << e.value << "  " << std::left << std::setw(24) << e.name << std::right;
        if (e.code) out << " code " << *e.code;
        out << "  rgb " << std::fixed << std::setprecision(2) << e.color.r << " " << e.color.g << " " << e.color.b
            << std::defaultfloat << "\n";
    }
    if (table.entries.size() > limit) out << "  ... " << table.entries.size() - limit << " more\n";
}

void printLabelCounts(std::ostream& out, const Labels& labels)
{
    const auto counts = labels.histogram();
    out << "present:    " << counts.size() - (counts.empty() || counts.front().first != 0 ? 0 : 1)
        << " labels (value, name, voxels)\n";
    int shown = 0;
    for (const auto& [value, count] : counts) {
        if (value == 0 || ++shown > 12) continue;
        const LabelEntry* e = labels.table.find(value);
        out << "  " << std::setw(5) << value << "  " << std::left << std::setw(24) << (e ? e->name : "") << std::right
            << count << " voxels\n";
    }
    if (shown > 12) out << "  ... " << shown - 12 << " more\n";
}

int infoScene(const SceneOptions& options, bool dot)
{
    auto s = Session::open(options);
    if (dot) {
        std::cout << s->graph.toDot(s->scene);
        return 0;
    }
    s->evaluate();
    std::cout << "scene:      " << s->scene.path << " (" << countText(s->scene.nodes.size(), "node") << ")\n"
              << "order:      " << join(s->graph.order(), " -> ") << "\n";
    const auto& seconds = s->evaluator->stats().seconds;
    for (const auto& id : s->graph.order()) {
        const NodeSpec& node = *s->scene.find(id);
        std::cout << "\n" << id << " (" << node.type;
        if (seconds.count(id) && seconds.at(id) >= 0.01) std::cout << ", evaluated in " << formatNumber(std::round(seconds.at(id) * 100) / 100) << " s";
        std::cout << ")\n";
        for (const auto& [port, value] : s->evaluator->outputs(id))
            std::cout << "  " << port << ": " << value->type().name() << ", " << value->describe() << "\n";
    }
    const auto& st = s->evaluator->stats();
    std::cout << "\nevaluated " << st.evaluated << ", from cache " << st.loaded << "\n";
    return 0;
}

// A 3D Slicer segmentation's segments, by layer and value.
void printSegments(std::ostream& out, const VolumeInfo& info)
{
    if (info.segments.empty()) return;
    out << "segments:   " << info.segments.size() << " in " << info.components << (info.components == 1 ? " layer" : " layers")
        << " (3D Slicer segmentation)\n";
    for (const auto& s : info.segments) {
        out << "  layer " << s.layer << " value " << std::setw(3) << s.labelValue << "  " << s.name;
        if (s.color) out << std::fixed << std::setprecision(2) << "  rgb " << s.color->r << " " << s.color->g << " " << s.color->b << std::defaultfloat;
        out << "\n";
    }
}

// A mesh file as MGR reads it: counts, bounds in LPS, whether it is closed, area and volume.
void printMesh(std::ostream& out, const Mesh& m)
{
    out << "format:     mesh\n" << "mesh:       " << m.describe() << "\n";
    const glm::vec3 lo = m.boundsMin(), hi = m.boundsMax();
    out << "bounds:     [" << formatNumber(lo.x) << ", " << formatNumber(hi.x) << "] x [" << formatNumber(lo.y) << ", "
        << formatNumber(hi.y) << "] x [" << formatNumber(lo.z) << ", " << formatNumber(hi.z) << "] mm (LPS)\n";
    const double volume = m.volume();
    out << "surface:    " << formatNumber(m.area()) << " mm2, "
        << (isClosed(m) ? "closed, encloses " + formatNumber(volume) + " mm3" + (volume < 0 ? " (wound inward)" : "")
                        : std::string("open (edges used by one triangle, or by more than two)"))
        << "\n";
}

int describeFile(std::ostream& out, const fs::path& path, const InfoOptions& options)
{
    const std::string ext = path.extension().string();
    out << "file:       " << path.string() << "\n";
    if (isColorLutFile(path)) {
        const ColorLut lut = readColorLut(path);
        out << "format:     mricron color table (256 RGB, planar)\n";
        for (int i : {0, 1, 64, 128, 192, 255})
            out << "  " << std::setw(3) << i << "  rgb " << std::fixed << std::setprecision(2)
                      << lut[static_cast<size_t>(i)].r << " " << lut[static_cast<size_t>(i)].g << " "
                      << lut[static_cast<size_t>(i)].b << std::defaultfloat << "\n";
        return 0;
    }
    if (ext == ".txt" || ext == ".ctbl" || ext == ".label") {
        out << "format:     label table\n";
        printTable(out, readLabelTable(path), 20);
        return 0;
    }
    if (ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".tif" || ext == ".tiff" || ext == ".exr" ||
        ext == ".tga" || ext == ".bmp") {
        const Image2D image = readImage2D(path);
        out << "format:     2D image\n" << "image:      " << image.describe() << "\n";
        return 0;
    }
    const auto& meshes = meshReadExtensions();
    if (std::find(meshes.begin(), meshes.end(), meshExtension(path)) != meshes.end()) {
        printMesh(out, readMesh(path));
        return 0;
    }
    const auto series = listDicomSeries(path);
    if (series.size() > 1) {
        out << "series:     " << series.size() << " DICOM series (pick one with --series, or 'series:' in a scene)\n";
        for (const auto& line : series) out << "  " << line << "\n";
        if (options.series.empty()) return 0;
    }
    const VolumeInfo info = readVolumeInfo(path, options.series);
    out << "format:     " << info.format << (info.files > 1 ? " (" + std::to_string(info.files) + " files)" : "")
              << "\n";
    if (!info.series.empty()) out << "series:     " << info.series << "\n";
    if (!info.orientation.empty()) out << "placed by:  " << info.orientation << "\n";
    Labels v;
    static_cast<Volume&>(v) = readVolume(path, options.series);
    printVolume(out, v);
    printSegments(out, info);
    if (!info.segments.empty() && (options.labels || !options.table.empty())) {
        std::vector<std::string> overlaps;  // counted as image.labels merges the layers
        v = labelsFromSegments(v, info.segments, std::nullopt, mgr::quoted(path), overlaps);
        for (const auto& line : overlaps) out << "note:       " << line << "\n";
    }
    if (!options.table.empty()) v.table = readLabelTable(options.table);
    if (options.labels || !options.table.empty()) printLabelCounts(out, v);
    return 0;
}

// Everything is read before anything is printed: a file that fails prints only the error.
int infoFile(const fs::path& path, const InfoOptions& options)
{
    std::ostringstream out;
    const int code = describeFile(out, path, options);
    std::cout << out.str();
    return code;
}

glm::dvec3 parsePoint(const std::string& text)
{
    const auto parts = split(text, ',');
    glm::dvec3 p;
    bool ok = parts.size() == 3;
    for (size_t i = 0; ok && i < 3; ++i) {
        char* end = nullptr;
        p[static_cast<int>(i)] = std::strtod(parts[i].c_str(), &end);
        ok = end != parts[i].c_str() && *end == '\0';
    }
    if (!ok) throw SceneError({"command line", 0, 0}, "", "--at", "expected X,Y,Z in mm, got '" + text + "'");
    return p;
}

// A node's output, evaluated with what it needs: what probe and export start from.
struct Evaluated {
    std::unique_ptr<Session> session;
    PortValuePtr value;
};

Evaluated evaluateOne(const SceneOptions& options, const std::string& reference)
{
    Evaluated e{Session::open(options), nullptr};
    const auto [id, port] = splitReference(reference);
    Session& s = *e.session;
    if (!s.scene.find(id)) throw SceneError({s.scene.path, 0, 0}, id, "", "no such node" + didYouMean(id, s.scene.ids()));
    s.evaluate({id});
    e.value = s.evaluator->value(reference);
    return e;
}

std::string lowerCase(std::string s)
{
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

bool hasExtension(const std::string& file, const std::vector<std::string>& extensions)
{
    const std::string lower = lowerCase(file);
    return std::any_of(extensions.begin(), extensions.end(), [&](const std::string& e) { return lower.ends_with(e); });
}

}  // namespace

int validateCommand(const std::vector<std::string>& scenes, const SceneOptions& options)
{
    int status = 0;
    for (const auto& file : scenes) {
        SceneOptions one = options;
        one.scene = file;
        const int code = guarded([&] {
            auto s = Session::open(one);
            s->evaluator->check(s->scene, s->graph);
            std::cout << file << ": ok (" << countText(s->scene.nodes.size(), "node") << ")\n";
            return 0;
        });
        status = std::max(status, code);
    }
    return status;
}

int infoCommand(const std::string& file, const SceneOptions& options, const InfoOptions& info)
{
    const fs::path path(file);
    if (path.extension() == ".yaml" || path.extension() == ".yml") {
        SceneOptions one = options;
        one.scene = file;
        return infoScene(one, info.dot);
    }
    try {
        return infoFile(path, info);
    } catch (const IoError& e) {
        throw SceneError({file, 0, 0}, "", "", e.what());
    }
}

int probeCommand(const SceneOptions& options, const std::string& node, const std::string& at, bool ras)
{
    // Slicer's RAS is LPS with x and y negated.
    const glm::dvec3 given = parsePoint(at);
    const glm::dvec3 world = ras ? glm::dvec3(-given.x, -given.y, given.z) : given;
    const Evaluated e = evaluateOne(options, node);
    const std::string probed = e.value->probe(world.x, world.y, world.z);
    if (probed.empty())
        throw SceneError({e.session->scene.path, 0, 0}, splitReference(node).first, "",
                         std::string("a ") + e.value->type().name() + " has no value at a point (probe volumes, labels, catalogs)");
    std::cout << "node:   " << node << " (" << e.value->type().name() << ")\n"
              << "world:  " << vec3Text(world, ", ") << " mm (LPS)" << (ras ? " = " + vec3Text(given, ", ") + " mm (RAS)" : std::string()) << "\n"
              << probed;
    if (const auto* volume = dynamic_cast<const Volume*>(e.value.get()); volume && !volume->containsIndex(volume->geometry.worldToIndex(world))) {
        // Outside the grid is bad input: say where the grid is, and exit 2.
        const Geometry& g = volume->geometry;
        glm::dvec3 lo(1e300), hi(-1e300);
        for (int k = 0; k < 8; ++k) {
            const glm::dvec3 corner = g.indexToWorld(glm::dvec3((k & 1) ? g.size.x - 1 : 0, (k & 2) ? g.size.y - 1 : 0, (k & 4) ? g.size.z - 1 : 0));
            lo = glm::min(lo, corner), hi = glm::max(hi, corner);
        }
        throw SceneError({"command line", 0, 0}, "", "--at", vec3Text(world, ", ") + " mm (LPS) lies outside the grid of '" + node + "': x " + formatNumber(lo.x) +
                                           " .. " + formatNumber(hi.x) + ", y " + formatNumber(lo.y) + " .. " + formatNumber(hi.y) + ", z " +
                                           formatNumber(lo.z) + " .. " + formatNumber(hi.z) + " mm");
    }
    return 0;
}

int exportCommand(const SceneOptions& options, const std::string& node, const std::string& output)
{
    checkOutputFolder(output, "-o");
    const Evaluated e = evaluateOne(options, node);
    const ValueTypeDef& def = valueType(e.value->type());
    if (!def.exporter)
        throw SceneError({e.session->scene.path, 0, 0}, splitReference(node).first, "",
                         "export writes " + join(valueTypeNames([](const ValueTypeDef& d) { return d.exporter.has_value(); }), ", ") +
                             ", not " + def.type.name());
    try {
        if (!hasExtension(output, def.exporter->extensions))
            throw IoError("'" + output + "': a " + def.type.name() + " is written as " + join(def.exporter->extensions, ", "));
        def.exporter->write(*e.value, output);
    } catch (const IoError& err) {
        throw SceneError({"command line", 0, 0}, "", "-o", err.what());
    }
    std::cout << "wrote " << output << ": " << e.value->describe() << "\n";
    return 0;
}

}  // namespace mgr::cli
