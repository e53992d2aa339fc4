#include "tools/cli/session.h"

#include <algorithm>
#include <iostream>

#include "runtime/base/text.h"
#include "runtime/glsl/program_builder.h"
#include "runtime/io/mesh_io.h"
#include "runtime/io/volume_io.h"
#include "runtime/render/output.h"

namespace mgr::cli {

namespace fs = std::filesystem;

namespace {

bool endsWithAny(const std::string& name, const std::vector<std::string>& suffixes)
{
    std::string lower = name;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    return std::any_of(suffixes.begin(), suffixes.end(), [&](const std::string& s) {
        return lower.size() >= s.size() && lower.compare(lower.size() - s.size(), s.size(), s) == 0;
    });
}

// "a volume", "a mesh", "an image", "a folder", or "" for what may be a scene.
std::string dataKind(const fs::path& file)
{
    std::error_code ec;
    if (fs::is_directory(file, ec)) return "a folder (a DICOM series?)";
    if (isVolumeFile(file)) return "a volume";
    if (endsWithAny(file.filename().string(), meshReadExtensions())) return "a mesh";
    if (endsWithAny(file.filename().string(), {".png", ".jpg", ".jpeg", ".exr", ".tif", ".tiff", ".bmp"})) return "an image";
    return "";
}

// A YAML single-quoted scalar.
std::string quoted(const std::string& text)
{
    std::string out = "'";
    for (char ch : text) out += ch == '\'' ? std::string("''") : std::string(1, ch);
    return out + "'";
}

}  // namespace

bool isVolumeFile(const fs::path& file)
{
    return endsWithAny(file.filename().string(), {".nrrd", ".nhdr", ".nii", ".nii.gz", ".mha", ".mhd", ".hdr", ".img", ".dcm"});
}

bool isVolumeSource(const fs::path& path)
{
    std::error_code ec;
    return isVolumeFile(path) || fs::is_directory(path, ec) || path.filename() == "DICOMDIR";
}

void checkIsScene(const fs::path& file)
{
    std::error_code ec;
    if (!fs::exists(file, ec)) throw SceneError({file.string(), 0, 0}, "", "", "'" + file.string() + "': no such file or folder");
    const std::string kind = dataKind(file);
    if (kind.empty()) return;
    const std::string name = file.string();
    throw SceneError({name, 0, 0}, "", "",
                     "this is " + kind + ", not a scene: `mgr info " + name + "` describes it" +
                         (isVolumeSource(file) ? ", `mgr view " + name + "` opens it in a default scene" : std::string()) +
                         "; a scene is a .yaml file naming it (README, 'A scene')");
}

void checkOutputFolder(const fs::path& output, const std::string& option)
{
    const fs::path folder = output.parent_path();
    std::error_code ec;
    if (folder.empty() || fs::is_directory(folder, ec)) return;
    throw SceneError({"command line", 0, 0}, "", option,
                     "'" + output.string() + "': the folder '" + folder.string() + "' does not exist" +
                         (fs::exists(folder, ec) ? " (it is a file)" : "") + "; make it first");
}

std::string sliceNodes(const std::string& prefix, const std::string& volume, const Volume& v)
{
    double center = 0.5 * (v.range[0].min + v.range[0].max), width = std::max(v.range[0].max - v.range[0].min, 1.0);
    if (v.window) center = v.window->center, width = v.window->width;
    else if (v.units == "HU") center = 40, width = 400;
    auto fragment = [](const char* name) { return quoted((shaderDir() / "fragments" / name).string()); };
    const std::string& p = prefix;
    std::string out = "  " + p + "value: {type: shader.fragment, file: " + fragment("sample.glsl") + ", inputs: {volume: " + volume + "}}\n"
                      "  " + p + "window: {type: shader.fragment, file: " + fragment("window.glsl") + ", inputs: {value: " + p +
                      "value.value}, params: {center: " + formatNumber(center) + ", width: " + formatNumber(width) + "}}\n"
                      "  " + p + "grey: {type: shader.fragment, file: " + fragment("grayscale.glsl") + ", inputs: {level: " + p +
                      "window.windowed}, params: {opacity: 1.0, ramp: false}}\n";
    for (const char* o : {"axial", "coronal", "sagittal"})
        out += "  " + p + o + ": {type: compositor.slice_view, volume: " + volume + ", orientation: " + o + ", color: " + p + "grey.color}\n";
    return out;
}

std::string defaultVolumeScene(const fs::path& volume, const std::string& series)
{
    const Volume v = readVolume(volume, series);
    const std::string file = quoted(fs::absolute(volume).string());
    return "mgr: 1\n"
           "doc: A default scene for one volume (mgr view VOLUME), ray cast in its window beside three slices.\n"
           "nodes:\n"
           "  volume: {type: image.volume, file: " + file + (series.empty() ? "" : ", series: " + quoted(series)) + "}\n" +
           sliceNodes("", "volume", v) +
           "  faint: {type: shader.fragment, file: " + quoted((shaderDir() / "fragments" / "grayscale.glsl").string()) +
           ", inputs: {level: window.windowed}, params: {opacity: 0.05}}\n"
           "  three_d: {type: compositor.raycast, volume: volume, color: faint.color}\n"
           "  four: {type: compositor.tiles, views: [three_d, axial, coronal, sagittal]}\n"
           "output: {view: four}\n";
}

std::unique_ptr<Session> Session::open(const SceneOptions& options)
{
    checkIsScene(options.scene);
    auto s = std::make_unique<Session>();
    s->scene = loadScene(options.scene, LoadOptions{.overrides = options.overrides, .edits = {}, .addedNodes = {}}, s->schemas);
    s->graph = Graph::build(s->scene);
    outputRequest(s->scene);  // the output block's cameras and paths, before any work
    std::optional<std::filesystem::path> cache;
    if (!options.noCache) cache = options.cacheDir.empty() ? defaultCacheDir() : std::filesystem::path(options.cacheDir);
    s->evaluator = std::make_unique<Evaluator>(s->schemas, cache);
    return s;
}

void Session::evaluate(const std::vector<std::string>& targets)
{
    evaluator->check(scene, graph);
    evaluator->evaluate(scene, graph, targets);
    for (const auto& w : evaluator->warnings(scene, graph)) std::cerr << w << "\n";
}

int guarded(const std::function<int()>& body)
{
    try {
        return body();
    } catch (const SceneError& e) {
        std::cerr << e.format() << "\n";
        return 2;
    } catch (const IoError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 2;
    } catch (const RuntimeError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    } catch (const std::bad_alloc&) {
        std::cerr << "error: out of memory\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "internal error: " << e.what() << "\n";
        return 1;
    }
}

}  // namespace mgr::cli
