#pragma once
// What a shader.fragment node evaluates to: its definition, parameter values and resolved
// inputs (other fragments' outputs, data, or compositor builtins). No GL: a compositor turns a
// set of these into one program.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "runtime/glsl/fragment_def.h"
#include "runtime/model/box_tree.h"
#include "runtime/engine/port.h"
#include "runtime/engine/scene_error.h"

namespace mgr {

class FragmentValue;

struct FragmentBinding {
    std::shared_ptr<const FragmentValue> fragment;  // a value input: the producing fragment ...
    std::string port;                               // ... and its output
    PortValuePtr data;                              // a data input: the volume, labels or image ...
    std::string reference;                          // ... as referenced ("ct", "pelvis.dose")
    std::string builtin;                            // a builtin input: the compositor's name for it
};

class FragmentValue : public PortValue {
public:
    std::string nodeId;
    std::shared_ptr<const FragmentDef> def;
    Json params;  // every header param, the scene's value or the header default
    std::map<std::string, FragmentBinding> inputs;
    SourceMark mark;           // the node, for messages
    SourceMark sourceMark;     // inline source: where its first line is in the scene file
    std::string scenePath;
    // A fragment whose header says what it gives `outside` its regions: the world boxes they lie
    // in, set by its node; nullopt (unknown, e.g. at a dry run) counts as everywhere.
    std::optional<std::vector<Box>> regions;

    static constexpr PortType kType{"fragment"};
    PortType type() const override { return kType; }
    std::string describe() const override;
};

}  // namespace mgr
