#pragma once
// Scenes are written in YAML and validated as JSON (valijson's yaml-cpp adapter is broken on
// Debian 12): this converts one to the other and maps JSON paths back to YAML marks.
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "runtime/engine/scene_error.h"

namespace mgr {

using Json = nlohmann::json;

// Bounds on one YAML document, after alias expansion (docs/hardening.md): deeper nesting,
// more values or an alias to a node that contains it is an error, never a stack overflow or
// an exponential walk ("billion laughs").
constexpr int kMaxYamlDepth = 64;
constexpr size_t kMaxYamlValues = 200000;
constexpr size_t kMaxYamlBytes = 16u << 20;

// yaml-cpp's parse of `text`, checked against the bounds. Errors are SceneErrors at
// path:line:col, lines counted from `firstLine` (a header inside a larger file).
YAML::Node readYaml(const std::string& text, const std::string& path, int firstLine = 1);

// The bounds alone, for a tree built or edited after parsing.
void checkYamlBounds(const YAML::Node& root, const std::string& path, int firstLine = 1);

// Plain scalars are typed by YAML 1.2's core schema (null, bool, int, float, else string);
// quoted scalars are always strings. A repeated mapping key is a SceneError at its second
// occurrence. `path` is the file name used in errors.
Json yamlToJson(const YAML::Node& node, const std::string& path);

// Finds the YAML node at a path of keys and sequence indices into `out`; false if there is
// none. (yaml-cpp has no reliable "missing" node: one made as Undefined reports IsDefined().)
bool findYaml(const YAML::Node& root, const std::vector<std::string>& segments, YAML::Node& out);

// The 1-based mark of the deepest node that exists along `segments`.
SourceMark markAt(const YAML::Node& root, const std::vector<std::string>& segments,
                  const std::string& path);

SourceMark toSourceMark(const YAML::Mark& mark, const std::string& path);

// The JSON value at a path ("window.center", "size.0"), or nullptr.
const Json* jsonAt(const Json& root, const std::vector<std::string>& segments);

}  // namespace mgr
