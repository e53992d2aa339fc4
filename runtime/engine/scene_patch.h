#pragma once
// Writing edits ("node.param=value", as --set takes them) into a scene file's text in place:
// each edit replaces only the value it changes, or adds its key where it is missing, so the
// comments, key order and layout of everything else stay as the user wrote them.
#include <optional>
#include <string>
#include <vector>

namespace mgr {

// The text with the edits written in, or nullopt when one cannot be placed in the text (a key
// inside an alias or a multi-line block scalar, say); editedSceneText then re-emits the scene.
// Throws SceneError for malformed YAML or an edit naming no node.
std::optional<std::string> patchSceneText(const std::string& text, const std::string& path,
                                          const std::vector<std::string>& edits);

}  // namespace mgr
