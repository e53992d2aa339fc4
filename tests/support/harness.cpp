#include "tests/support/harness.h"

#include <doctest/doctest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "runtime/io/volume_io.h"

namespace mgr::test {

namespace fs = std::filesystem;

namespace {
std::string readAll(const fs::path& file)
{
    std::ifstream in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}
}  // namespace

TempDir::TempDir()
{
    static std::atomic<int> counter{0};
    path_ = fs::temp_directory_path() /
            ("mgr-test-" + std::to_string(getpid()) + "-" + std::to_string(counter++));
    fs::remove_all(path_);
    fs::create_directories(path_);
}

TempDir::~TempDir()
{
    std::error_code ec;
    fs::remove_all(path_, ec);
}

void writeText(const fs::path& file, const std::string& text)
{
    std::ofstream out(file, std::ios::binary);
    out << text;
}

PortValuePtr SceneFixture::evaluate(const std::string& reference)
{
    evaluator.evaluate(scene, graph, {splitReference(reference).first});
    return evaluator.value(reference);
}

std::unique_ptr<SceneFixture> loadFile(const fs::path& file, const std::vector<std::string>& overrides)
{
    auto f = std::make_unique<SceneFixture>();
    f->dir = file.parent_path();
    f->scene = loadScene(file, LoadOptions{.overrides = overrides, .edits = {}, .addedNodes = {}}, f->schemas);
    f->graph = Graph::build(f->scene);
    f->evaluator.check(f->scene, f->graph);
    return f;
}

std::unique_ptr<SceneFixture> loadYaml(const std::string& yaml, const std::vector<std::string>& overrides)
{
    static TempDir scratch;  // lives for the test run; each scene gets its own file
    static int n = 0;
    const fs::path file = scratch / ("scene" + std::to_string(n++) + ".yaml");
    writeText(file, yaml);
    return loadFile(file, overrides);
}

namespace {
SceneError expectErrorFrom(const std::function<std::unique_ptr<SceneFixture>()>& load, const std::string& what)
{
    try {
        auto f = load();
        f->evaluator.evaluate(f->scene, f->graph);
    } catch (const SceneError& e) {
        return e;
    }
    FAIL("expected a SceneError from " << what);
    return SceneError({}, "", "", "");
}
}  // namespace

SceneError expectSceneErrorInFile(const fs::path& file)
{
    return expectErrorFrom([&] { return loadFile(file); }, file.string());
}

SceneError expectSceneError(const std::string& yaml)
{
    return expectErrorFrom([&] { return loadYaml(yaml); }, ":\n" + yaml);
}

CommandResult runMgr(const std::string& args) { return runCommand(std::string(MGR_BINARY) + " " + args); }

CommandResult runCommand(const std::string& shellCommand)
{
    TempDir dir;
    const std::string command = shellCommand + " >" + (dir / "out").string() + " 2>" + (dir / "err").string();
    const int status = std::system(command.c_str());
    CommandResult r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = readAll(dir / "out");
    r.err = readAll(dir / "err");
    return r;
}

Volume makeVolume(const Geometry& geometry, ScalarType scalar, const std::function<double(int, int, int)>& value)
{
    Volume v = Volume::allocate(geometry, scalar);
    for (int k = 0; k < geometry.size.z; ++k)
        for (int j = 0; j < geometry.size.y; ++j)
            for (int i = 0; i < geometry.size.x; ++i) v.set(v.index(i, j, k), 0, value(i, j, k));
    v.computeRange();
    return v;
}

fs::path writeVolumeFile(const fs::path& file, const Geometry& geometry, ScalarType scalar,
                         const std::function<double(int, int, int)>& value)
{
    writeVolume(makeVolume(geometry, scalar, value), file);
    return file;
}

bool haveSampleData() { return fs::exists(fs::path(MGR_DATA_DIR) / "cranium" / "ct.nrrd"); }

}  // namespace mgr::test
