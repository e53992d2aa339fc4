#pragma once
// Composes one GLSL program from a compositor template and the fragments its sinks reach.
// The generator only wires: it declares uniforms and samplers, copies each fragment function
// once, and fills each `#pragma mgr_stage(...)` slot with calls in stage order. `#line`
// directives let a driver error be traced back to a scene line.
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "runtime/glsl/fragment_value.h"

namespace mgr {

// A compositor template: GLSL with a header naming the builtins it offers fragments and the
// sinks through which fragments hand values back (shaders/compositors/*.glsl). The sinks are
// declared only there: a compositor node's sink parameters, their port types and their schema
// come from its template.
struct TemplateDef {
    struct Sink {
        std::string name;
        std::string type;
        Stage after;      // the slot after which the template reads it
        std::string doc;  // for the compositor's schema
    };
    std::filesystem::path file;
    std::string text;  // the template without its header
    int textLine = 1;  // 1-based line of `text` in the file
    std::map<std::string, std::string> builtins;  // name -> GLSL type; the variable is ray_<name>
    std::string builtinSet;                       // the shared list's name ("ray_builtins"), if any
    std::vector<Stage> stages;                    // its `#pragma mgr_stage` slots, in order
    std::vector<std::string> nodes;               // header `nodes`: the node types it makes programs for (messages)
    std::vector<std::string> libraries;           // header `requires`: shaders/lib/<name>.glsl the template calls into
    std::vector<Sink> sinks;
    std::vector<std::string> needs;  // at least one of these sinks must be set (header `needs`)
    // Header `regions: NAME`: a bool the template's code holds true where samples may lie in
    // the regions of fragments with an `outside` (FragmentDef); the generator calls those only
    // under it, else assigns their `outside` values, and #defines MGR_REGIONS kMaxRegionBoxes
    // (and MGR_REGION_CAPS when one acts only where the builtin cut_normal is nonzero).
    std::string regionSwitch;

    static TemplateDef load(const std::filesystem::path& file);
    const Sink* sink(const std::string& name) const;
};

// A fragment output wired to one of the template's sinks, from the compositor node's parameter.
struct SinkBinding {
    std::shared_ptr<const FragmentValue> fragment;
    std::string port;
    std::string field;  // the compositor's parameter, for messages
};

// Source string k of a `#line n k` directive.
struct LineSource {
    std::string file;    // the file the lines belong to (a .glsl, or the scene for inline GLSL)
    std::string nodeId;  // the node to blame
    SourceMark mark;     // the node's mark, for glue errors
    bool glue = false;   // generated call code: report at the node's line
};

struct UniformSetting {
    std::string name;
    std::string type;  // GLSL type
    Json value;
};

struct SamplerSetting {
    std::string sampler;  // t_<ref>
    std::string info;     // i_<ref>
    std::string type;     // volume, labels, image2d
    std::string reference;
    PortValuePtr data;
};

struct GeneratedProgram {
    std::string source;
    std::vector<LineSource> sources;
    std::vector<UniformSetting> uniforms;
    std::vector<SamplerSetting> samplers;
    std::vector<std::string> fragments;  // node ids, in call order
    std::set<std::string> sinks;         // the sinks that are set
    // The fragments called only under the template's region switch: their regions are the
    // boxes the template must be told (empty: no MGR_REGIONS).
    std::vector<std::shared_ptr<const FragmentValue>> bounded;
    bool capBounded = false;  // one of them acts only on caps (#define MGR_REGION_CAPS)
};

// The region boxes a template with a region switch is given at most (MGR_REGIONS).
constexpr int kMaxRegionBoxes = 16;

struct ProgramRequest {
    const TemplateDef* compositorTemplate = nullptr;
    std::map<std::string, SinkBinding> sinks;
    std::string compositorId;
    SourceMark compositorMark;
    std::vector<std::string> defines;  // "NAME VALUE" lines for the template's own switches
    bool regions = false;  // call fragments with an `outside` under the template's region switch
};

// Throws SceneError for wiring the generator cannot do (a value from a later stage, a sink
// from too late a stage, a missing builtin).
GeneratedProgram generateProgram(const ProgramRequest& request);

// The driver's first error as a SceneError at the scene line it comes from.
SceneError mapShaderError(const std::string& log, const GeneratedProgram& program, const ProgramRequest& request);

// shaders/ in the resource folder.
std::filesystem::path shaderDir();
// The GLSL files that declare the registered value types' info structs (their GpuBinding's
// `glsl`, relative to shaderDir() unless absolute): part of every program.
std::vector<std::filesystem::path> valueTypeDeclarations();

}  // namespace mgr
