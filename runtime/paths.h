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

// The whole file; throws IoError naming it.
std::string readFile(const std::filesystem::path& file);

// Writes `bytes` to `target` through a temporary file in the same folder and a rename, so a
// reader never sees a partial file and a failed write leaves no file.
void writeFileAtomically(const std::filesystem::path& target, const std::string& bytes);
void writeFileAtomically(const std::filesystem::path& target, const std::function<void(std::ostream&)>& write);

}  // namespace mgr
