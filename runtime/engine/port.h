#pragma once
// The values that flow along the graph's edges. A value type is a registered unit
// (runtime/engine/value_type.h): this header only names them.
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace mgr {

// A port's value type, by its registered name ("volume", "labels", "fragment"). Each value
// class names its own (`Volume::kType`); what a type can do (cache, export, GPU binding) is in
// its registration, found by this name.
class PortType {
public:
    constexpr explicit PortType(const char* name) : name_(name) {}
    constexpr const char* name() const { return name_; }
    friend bool operator==(PortType a, PortType b) { return std::string_view(a.name_) == b.name_; }
    friend bool operator<(PortType a, PortType b) { return std::string_view(a.name_) < b.name_; }

private:
    const char* name_;
};

// Base of every value a node outputs. Values are immutable once made, shared between the
// memo cache and consumers.
class PortValue {
public:
    virtual ~PortValue() = default;
    virtual PortType type() const = 0;
    // One line for `mgr info`: "256 x 256 x 108 int16, 0.957 x 0.957 x 1.5 mm".
    virtual std::string describe() const = 0;
    // What `mgr probe` prints at a world point (mm): lines of "key: value"; empty when the
    // value cannot be probed.
    virtual std::string probe(double x, double y, double z) const
    {
        (void)x, (void)y, (void)z;
        return {};
    }
    // What is wrong with the value though it is usable (a fit worse than its tolerances), one
    // sentence each; the commands print them as warnings at the node.
    virtual std::vector<std::string> warnings() const { return {}; }
};

using PortValuePtr = std::shared_ptr<const PortValue>;

// A node's outputs by port name.
using Outputs = std::map<std::string, PortValuePtr>;

}  // namespace mgr
