#pragma once
// Building a fragment's value from its node, shared by shader.fragment's evaluate() and by
// compositors that generate their program at `mgr validate` time, before any data is read.
#include <functional>
#include <optional>
#include <set>
#include <vector>

#include "runtime/glsl/fragment_value.h"
#include "runtime/engine/scene.h"
#include "runtime/model/box_tree.h"
#include "runtime/model/volume.h"

namespace mgr {

// The value of the input written at `key` ("inputs.value"): the upstream fragment or data,
// or nullptr where it is not available (data at validation time).
using InputResolver = std::function<PortValuePtr(const std::string& key)>;

// The world boxes of the voxel cells (a nearest-voxel lookup reads a value within half a voxel
// of a centre, plus a twentieth of a voxel for rounding) whose `component` holds each of
// `values`, one box per value present; `values` empty: each nonzero value present. Nullopt
// where that cannot be told (a value beyond 65535, a fractional one): everywhere.
std::optional<std::vector<Box>> valueBoxes(const Volume& v, int component, const std::set<int>& values);

std::shared_ptr<const FragmentValue> buildFragment(const Scene& scene, const NodeSpec& node, const InputResolver& resolve);

// The JSON schema a node of this fragment is validated against, made from its header. With
// `forFile`, the `file` parameter must name this fragment's file (the committed
// schemas/fragments/*.schema.json, written by `mgr fragment-schemas`).
Json fragmentSchema(const FragmentDef& def, bool forFile);

}  // namespace mgr
