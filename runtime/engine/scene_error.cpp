#include "runtime/engine/scene_error.h"

namespace mgr {

namespace {
std::string compose(const SourceMark& mark, const std::string& nodeId, const std::string& field,
                    const std::string& message, const char* severity = "error")
{
    std::string out = mark.path.empty() ? std::string("<scene>") : mark.path;
    if (mark.line > 0) {
        out += ":" + std::to_string(mark.line);
        if (mark.column > 0) out += ":" + std::to_string(mark.column);
    }
    out += std::string(": ") + severity + ": ";
    if (!nodeId.empty()) out += "node '" + nodeId + "': ";
    if (!field.empty()) out += field + ": ";
    return out + message;
}
}  // namespace

SceneError::SceneError(SourceMark mark, std::string nodeId, std::string field, std::string message)
    : std::runtime_error(compose(mark, nodeId, field, message)),
      mark_(std::move(mark)),
      nodeId_(std::move(nodeId)),
      field_(std::move(field)),
      message_(std::move(message))
{
}

std::string SceneError::format() const { return what(); }

std::string formatWarning(const SourceMark& mark, const std::string& nodeId, const std::string& message)
{
    return compose(mark, nodeId, "", message, "warning");
}

}  // namespace mgr
