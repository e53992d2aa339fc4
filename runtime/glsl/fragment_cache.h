#pragma once
// Fragment definitions and compositor templates parsed once per file content: the graph asks
// for a node's ports, the loader for its schema and the node for its definition, all from the
// same parse. Safe from any thread.
#include <filesystem>
#include <memory>

#include "runtime/glsl/fragment_def.h"
#include "runtime/glsl/program_builder.h"

namespace mgr {

// Reparses when the file's size or modification time changes. Throws IoError.
std::shared_ptr<const FragmentDef> cachedFragment(const std::filesystem::path& file);
// Inline GLSL, keyed by its text; `name` labels messages.
std::shared_ptr<const FragmentDef> cachedInlineFragment(const std::string& text, const std::filesystem::path& name);
// A compositor template, likewise reparsed when its file changes. Throws RuntimeError.
std::shared_ptr<const TemplateDef> cachedTemplate(const std::filesystem::path& file);

}  // namespace mgr
