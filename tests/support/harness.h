#pragma once
// Test helpers: scenes from inline YAML, evaluated without a window and without GL.
#include <filesystem>
#include <memory>
#include <string>

#include "runtime/engine/evaluator.h"
#include "runtime/model/volume.h"

namespace mgr::test {

// A scene written into a fresh temporary folder (so relative file paths resolve there),
// loaded, checked and ready to evaluate.
struct SceneFixture {
    std::filesystem::path dir;
    SchemaRegistry schemas;
    Scene scene;
    Graph graph;
    Evaluator evaluator{schemas};

    // Evaluates `id` (and what it needs) and returns its output `port` (default: the first).
    PortValuePtr evaluate(const std::string& reference);
    template <class T> std::shared_ptr<const T> evaluateAs(const std::string& reference)
    {
        auto value = std::dynamic_pointer_cast<const T>(evaluate(reference));
        if (!value) throw RuntimeError("'" + reference + "' has another type");
        return value;
    }
};

// `yaml` is the text of the scene file; `overrides` as from --set.
std::unique_ptr<SceneFixture> loadYaml(const std::string& yaml, const std::vector<std::string>& overrides = {});

// A scene file on disk (e.g. under tests/): its folder is where relative paths resolve.
std::unique_ptr<SceneFixture> loadFile(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});

// Loads, builds the graph, runs the checks and evaluates everything; returns the SceneError
// that must occur (fails the test if none does).
SceneError expectSceneError(const std::string& yaml);
SceneError expectSceneErrorInFile(const std::filesystem::path& file);

// A fresh, empty temporary folder, removed when the returned object dies.
class TempDir {
public:
    TempDir();
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::filesystem::path& path() const { return path_; }
    std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

private:
    std::filesystem::path path_;
};

void writeText(const std::filesystem::path& file, const std::string& text);

// Runs the mgr binary with `args` (a shell-quoted string); returns exit code, stdout, stderr.
struct CommandResult {
    int code = -1;
    std::string out;
    std::string err;
};
CommandResult runMgr(const std::string& args);
CommandResult runCommand(const std::string& command);  // any shell command

bool haveSampleData();  // tools/fetch-data.sh has run

// A volume whose voxel (i, j, k) holds value(i, j, k), on the given grid.
Volume makeVolume(const Geometry& geometry, ScalarType scalar, const std::function<double(int, int, int)>& value);
// The same, written to `file` (by extension, through ITK).
std::filesystem::path writeVolumeFile(const std::filesystem::path& file, const Geometry& geometry, ScalarType scalar,
                                      const std::function<double(int, int, int)>& value);

}  // namespace mgr::test
