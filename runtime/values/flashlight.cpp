// The flashlight value type (shape.flashlight): a sphere a compositor culls toward the camera.
#include "runtime/engine/value_type.h"
#include "runtime/model/importance.h"

namespace mgr {
namespace {
const ValueTypeRegistration flashlightType{ValueTypeDef{
    .type = Flashlight::kType,
    .doc = "a sphere in world mm that culls what lies between it and the camera (docs/importance.md)",
    .madeOn = MadeOn::AnyThread,
    .codec = std::nullopt,
    .exporter = std::nullopt,
    .gpu = std::nullopt,
}};
}  // namespace
}  // namespace mgr
