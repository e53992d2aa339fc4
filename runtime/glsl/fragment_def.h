#pragma once
// A shader fragment as its .glsl file declares it: the YAML header between
// "/*--- mgr-fragment" and "---*/" (stage, inputs, params, outputs) and the function after it.
#include <filesystem>

#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

#include "runtime/engine/yaml_json.h"

namespace mgr {

// Stages in the order they run (DESIGN.md "Shader fragments"). Ray samples: warp, fetch,
// classify, shade, composite. Surface pixels: attributes, shade, composite. A template has a
// slot for each stage it runs; a fragment of a stage it lacks is an error.
enum class Stage { Warp, Fetch, Attributes, Classify, Shade, Composite };
const char* stageName(Stage stage);
std::optional<Stage> stageFromName(const std::string& name);

struct FragmentPort {
    std::string name;
    std::string type;     // a GLSL value type (float, vec3, ...) or a value type with a GPU binding (volume, ...)
    std::string doc;
    std::string builtin;  // inputs only: supplied by the compositor ("position", "direction", ...)
    bool isData() const;  // bound as a sampler plus an info struct, not a value
};

struct FragmentParam {
    std::string name;
    std::string type;  // float, int, bool, vec2, vec3, vec4, color3, color4, transform (a mat4: textureTransform)
    Json defaultValue;
    std::optional<double> min, max;
    std::string ui;  // a hint for the viewer: slider, log, color, ...
    std::string doc;
    std::string glslType() const;  // color3 -> vec3, color4 -> vec4, transform -> mat4
};

// A `transform` parameter's matrix: {matrix: [[4 numbers] x 4]} (rows, the last [0, 0, 0, 1] for
// an affine map), or a similarity {scale: s or [sx, sy, sz], rotate: [rx, ry, rz] degrees (about
// x, then y, then z), translate: [tx, ty, tz]}: x -> translate + R (scale * x). Missing parts
// are the identity's.
glm::mat4 textureTransform(const Json& value);
// (A `transform` parameter's schema is schemas/common.schema.json's texture_transform.)

struct FragmentDef {
    std::string name;  // the function is mgr_<name>
    std::string doc;
    Stage stage = Stage::Classify;
    int order = 0;  // within a stage, lower first
    std::vector<FragmentPort> inputs;
    std::vector<FragmentParam> params;
    std::vector<FragmentPort> outputs;
    std::vector<std::string> libraries;  // header "requires": shaders/lib/<name>.glsl files the function calls into
    std::vector<std::string> sameGrid;   // header "same_grid": data inputs that must share one voxel grid
    // Header "reach: {field: F, amount: A}" of a warp: it moves a sample at most |A| times the
    // largest displacement of its field input F (for times in [0, 1]), beyond what its
    // position input moved. Lets a ray caster keep empty-space skipping under the warp.
    std::string reachField, reachAmount;
    // Header "outside: {OUTPUT: INPUT or 0, ...}": the fragment's node says where the fragment
    // acts (FragmentValue::regions, world boxes); outside them each OUTPUT equals its INPUT (or
    // its type's zero). Lets a ray caster run the fragment only where a ray crosses those boxes.
    std::vector<std::pair<std::string, std::string>> outside;
    // Header "region: {map: INPUT, component: N, values: PARAM}": the regions are the voxels of
    // the data input INPUT whose component N is one of the param's nonzero values (an int or a
    // vector of them; none nonzero: any nonzero value). shader.fragment computes their boxes.
    // Or "region: {cap: INPUT, unless: PARAM}": the fragment acts only where INPUT, the builtin
    // cut_normal, is nonzero (a ray's stretch behind a clip's cut face), unless the bool PARAM.
    struct Region {
        std::string map, values;
        int component = 0;
        std::string cap, unless;
    };
    std::optional<Region> region;

    std::filesystem::path file;
    std::string body;   // everything after the header
    int bodyLine = 1;   // the 1-based line of the file where `body` starts
    int headerLine = 1;

    const FragmentPort* input(const std::string& name) const;
    const FragmentPort* output(const std::string& name) const;
    const FragmentParam* param(const std::string& name) const;
    std::string functionName() const { return "mgr_" + name; }
    // The parameter list the header implies, in order: inputs (data inputs expand to a sampler
    // and an info struct), params, then outputs as `out`.
    std::vector<std::string> expectedSignature() const;
    // The parameter list the function is written with; empty if the function is missing.
    std::vector<std::string> writtenSignature() const;

    // Throws IoError "file:line: message" for a malformed header or a signature that differs.
    static FragmentDef parse(const std::filesystem::path& file);
    static FragmentDef parseText(const std::string& text, const std::filesystem::path& file);
};

// GLSL types a fragment port may have. A data port's type is a registered value type with a
// GPU binding (runtime/engine/value_type.h), which says its sampler and info struct. A type
// with no sampler (a plane) arrives as its struct alone, under the input's own name.
bool isGlslValueType(const std::string& type);
std::string samplerFor(const std::string& dataType);   // volume -> sampler3D
std::string infoStructFor(const std::string& dataType);  // volume -> MgrVolume

}  // namespace mgr
