#pragma once
// What every scene command does first: load and check the scene, build its graph.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "runtime/engine/evaluator.h"
#include "runtime/model/volume.h"

namespace mgr::cli {

struct SceneOptions {
    std::string scene;
    std::vector<std::string> overrides;  // --set
    std::string cacheDir;                // --cache; empty: the default
    bool noCache = false;                // --no-cache
};

struct Session {
    SchemaRegistry schemas;
    Scene scene;
    Graph graph;
    std::unique_ptr<Evaluator> evaluator;

    static std::unique_ptr<Session> open(const SceneOptions& options);
    // Checks and evaluates what `targets` need (everything when empty), then prints the
    // warnings of what was made to stderr.
    void evaluate(const std::vector<std::string>& targets = {});
};

// A SceneError naming the file when it is data, not a scene: a volume, a mesh, an image or a
// folder (which `mgr info` describes); nothing for a .yaml file or an unknown one.
void checkIsScene(const std::filesystem::path& file);
// Whether `file` is a volume by its name (NRRD, NIfTI, MetaImage, DICOM file).
bool isVolumeFile(const std::filesystem::path& file);
// Whether `mgr view` shows `path` in a default scene: a volume file, a folder (of DICOM files)
// or a DICOMDIR.
bool isVolumeSource(const std::filesystem::path& path);
// A scene for looking at one volume: ray cast in its window beside axial, coronal and sagittal
// slices (a four-up), for `mgr view VOLUME`; `series` picks one of a DICOM folder's series.
std::string defaultVolumeScene(const std::filesystem::path& volume, const std::string& series = {});
// The nodes of three greyscale slice views of `volume` (a node or "node.port" whose value is `v`),
// in its window (the file's, else 40 / 400 for HU, else its range), as YAML mapping lines with
// ids `prefix` + value, window, grey, axial, coronal and sagittal.
std::string sliceNodes(const std::string& prefix, const std::string& volume, const Volume& v);

// A SceneError for the command line's `option` when `output`'s folder does not exist: before any
// work, instead of the writer's own words after it.
void checkOutputFolder(const std::filesystem::path& output, const std::string& option);

// Runs `body`, printing errors the way the CLI contract says: SceneError -> stderr, exit 2;
// RuntimeError and anything else -> stderr, exit 1.
int guarded(const std::function<int()>& body);

}  // namespace mgr::cli
