#pragma once
// The viewer's panels as data: one control per parameter a node declares, made from its
// schema (types, ranges, enums, defaults, descriptions) and the "x-mgr-ui" hints, so that a
// new node type or fragment gets its widgets without C++. The viewer only draws them.
#include <optional>
#include <string>
#include <vector>

#include "runtime/engine/graph.h"

namespace mgr {

enum class ControlKind {
    Number,     // slider with min and max, else a drag field
    Integer,
    Toggle,
    Choice,     // enum, or a reference to another node's output
    Color,      // RGB or RGBA in [0, 1]
    Vector,     // fixed-size list of numbers
    Curve,      // transfer-function points: [value, r, g, b, a] rows
    Transform,  // {translate: [x, y, z] mm, rotate: [x, y, z] degrees}
    Text,       // shown, not edited (file names, strings)
};

struct Control {
    std::string key;  // dotted path inside the node: "params.ambient"
    ControlKind kind = ControlKind::Text;
    Json value;       // as written, else the schema's default (null if neither)
    std::optional<double> min, max;
    bool logScale = false;             // "x-mgr-ui": log
    std::vector<std::string> options;  // Choice
    int size = 0;                      // Vector and Color: number of components
    std::string doc;
};

struct NodeControls {
    std::string id, type;
    std::vector<Control> controls;
};

std::vector<NodeControls> controlsOf(const Scene& scene, const SchemaRegistry& schemas);

}  // namespace mgr
