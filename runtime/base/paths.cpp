#include "runtime/base/paths.h"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "runtime/base/limits.h"
#include "runtime/engine/scene_error.h"

namespace mgr {

namespace fs = std::filesystem;

fs::path resourceDir()
{
    if (const char* home = std::getenv("MGR_HOME"); home && *home) return home;
    return MGR_SOURCE_DIR;
}

fs::path schemaDir() { return resourceDir() / "schemas"; }
fs::path nodesDir() { return resourceDir() / "nodes"; }

std::string quoted(const fs::path& path)
{
    std::error_code ec;
    const fs::path shown = fs::proximate(path, ec);
    return "'" + (ec || shown.string().rfind("..", 0) == 0 ? path : shown).string() + "'";
}

std::string readFile(const fs::path& file)
{
    checkRegularFile(file, kMaxTextFileBytes);
    std::ifstream in(file, std::ios::binary);
    if (!in) throw IoError("cannot read '" + file.string() + "'");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void writeThroughTemporary(const fs::path& target, const std::function<void(const fs::path&)>& write)
{
    const fs::path temp = target.parent_path() / (".tmp-" + std::to_string(getpid()) + "-" + target.filename().string());
    std::error_code ec;
    try {
        write(temp);
    } catch (...) {
        fs::remove(temp, ec);
        throw;
    }
    fs::rename(temp, target, ec);
    if (ec) {
        fs::remove(temp, ec);
        throw IoError("'" + target.string() + "': cannot write: " + ec.message());
    }
}

void writeFileAtomically(const fs::path& target, const std::function<void(std::ostream&)>& write)
{
    writeThroughTemporary(target, [&](const fs::path& temp) {
        std::ofstream out(temp, std::ios::binary | std::ios::trunc);
        if (!out) throw IoError("cannot write '" + temp.string() + "'");
        write(out);
        out.close();
        if (!out) throw IoError("cannot write '" + target.string() + "' (disk full?)");
    });
}

void writeFileAtomically(const fs::path& target, const std::string& bytes)
{
    writeFileAtomically(target, [&](std::ostream& out) { out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); });
}

}  // namespace mgr
