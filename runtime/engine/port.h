#pragma once
// The types that flow along the graph's edges (DESIGN.md "Port types").
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mgr {

enum class PortType { Volume, Labels, Image2D, Mesh, Medial, Catalog, Fragment, Transform, Camera, Light, Plane, Frame };

const char* portTypeName(PortType type);
std::optional<PortType> portTypeFromName(const std::string& name);

// Base of every value a node outputs. Values are immutable once made, shared between the
// memo cache and consumers.
class PortValue {
public:
    virtual ~PortValue() = default;
    virtual PortType type() const = 0;
    // One line for `mgr info`: "256 x 256 x 108 int16, 0.957 x 0.957 x 1.5 mm".
    virtual std::string describe() const = 0;
    // What `mgr probe` prints at a world point (mm); empty: the value has no own probe.
    virtual std::string probe(double x, double y, double z) const
    {
        (void)x, (void)y, (void)z;
        return {};
    }
};

using PortValuePtr = std::shared_ptr<const PortValue>;

// A node's outputs by port name.
using Outputs = std::map<std::string, PortValuePtr>;

}  // namespace mgr
