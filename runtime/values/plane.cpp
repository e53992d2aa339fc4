// The plane value type: made by nodes, read by compositors; small, kept in memory only.
#include <sstream>

#include "runtime/engine/value_type.h"
#include "runtime/model/plane.h"

namespace mgr {

std::string Plane::describe() const
{
    std::ostringstream out;
    out << "plane through (" << point.x << ", " << point.y << ", " << point.z << ") mm, normal (" << normal.x << ", "
        << normal.y << ", " << normal.z << ")";
    return out.str();
}

namespace {
const ValueTypeRegistration planeType{ValueTypeDef{
    .type = Plane::kType,
    .doc = "a plane in world mm: a point and a unit normal",
    .madeOn = MadeOn::AnyThread,
    .codec = std::nullopt,
    .exporter = std::nullopt,
    .gpu = std::nullopt,
}};
}  // namespace

}  // namespace mgr
