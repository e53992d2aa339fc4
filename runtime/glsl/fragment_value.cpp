#include "runtime/glsl/fragment_value.h"

#include "runtime/engine/value_type.h"

namespace mgr {

namespace {
// A fragment is GLSL bound to its inputs: made anew by every evaluation, never stored or
// exported; its data inputs reach the GPU through their own types.
const ValueTypeRegistration fragmentType{ValueTypeDef{
    .type = FragmentValue::kType,
    .doc = "a GLSL function bound to its inputs, for one ray-sample stage",
    .madeOn = MadeOn::AnyThread,
    .codec = std::nullopt,
    .exporter = std::nullopt,
    .gpu = std::nullopt,
}};
}  // namespace

std::string FragmentValue::describe() const
{
    return std::string(stageName(def->stage)) + " fragment " + def->name + " (" + def->file.filename().string() + ")";
}

}  // namespace mgr
