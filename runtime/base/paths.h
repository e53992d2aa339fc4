#pragma once
// Where MGR finds its own resources (schemas, node schemas, shaders): $MGR_HOME, else the
// source tree it was built from.
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

namespace mgr {

std::filesystem::path resourceDir();
std::filesystem::path schemaDir();  // <home>/schemas: scene-level schemas
std::filesystem::path nodesDir();   // <home>/nodes: node families, each with its schemas

// 'path' for messages: relative to the working folder when it lies below it, as typed.
std::string quoted(const std::filesystem::path& path);

// The whole file; throws IoError naming it.
std::string readFile(const std::filesystem::path& file);

// Calls `write` with a temporary path beside `target` (".tmp-<pid>-<name>": the same
// extension, for writers that dispatch on it), then renames it into place. If `write` throws
// or the rename fails, the temporary is removed: a reader never sees a partial file and a
// failed write leaves none. Throws IoError naming `target`.
void writeThroughTemporary(const std::filesystem::path& target, const std::function<void(const std::filesystem::path&)>& write);

// Writes `bytes` to `target` through writeThroughTemporary.
void writeFileAtomically(const std::filesystem::path& target, const std::string& bytes);
void writeFileAtomically(const std::filesystem::path& target, const std::function<void(std::ostream&)>& write);

}  // namespace mgr
