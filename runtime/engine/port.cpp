#include "runtime/engine/port.h"

#include <array>
#include <utility>

namespace mgr {

namespace {
constexpr std::array<std::pair<PortType, const char*>, 12> kPortNames{{
    {PortType::Volume, "volume"},
    {PortType::Labels, "labels"},
    {PortType::Image2D, "image2d"},
    {PortType::Mesh, "mesh"},
    {PortType::Medial, "medial"},
    {PortType::Catalog, "catalog"},
    {PortType::Fragment, "fragment"},
    {PortType::Transform, "transform"},
    {PortType::Camera, "camera"},
    {PortType::Light, "light"},
    {PortType::Plane, "plane"},
    {PortType::Frame, "frame"},
}};
}  // namespace

const char* portTypeName(PortType type)
{
    for (const auto& [t, name] : kPortNames)
        if (t == type) return name;
    return "?";
}

std::optional<PortType> portTypeFromName(const std::string& name)
{
    for (const auto& [t, n] : kPortNames)
        if (name == n) return t;
    return std::nullopt;
}

}  // namespace mgr
