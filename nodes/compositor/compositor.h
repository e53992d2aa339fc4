#pragma once
// What every compositor does the same way: its sink parameters come from its template's
// header; it collects the fragments its sinks name (from its inputs, which the evaluator's dry
// pass also fills without data, for `mgr validate` and `mgr glsl`); generates the program; and,
// when it renders, compiles it (once per source), uploads the fragments' data and binds it.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "runtime/engine/node_context.h"
#include "runtime/gl/pipeline.h"
#include "runtime/glsl/program_builder.h"
#include "runtime/render/frame.h"
#include "runtime/render/program_state.h"
#include "runtime/values/volume.h"

namespace mgr::compositor {

// The template shaders/compositors/<name>.glsl, parsed once per file content.
std::shared_ptr<const TemplateDef> compositorTemplate(const std::string& name);

// The node's ports: the type's fixed ones plus one fragment input per sink of the template.
NodePorts ports(const NodeSpec& node, const std::string& templateName);
// The schema file of the node's type with a property for each sink of the template.
Json schema(const NodeSpec& node, const std::string& templateName);

struct Program {
    std::shared_ptr<const TemplateDef> tmpl;
    ProgramRequest request;  // points into tmpl
    GeneratedProgram generated;
};

// From the sink inputs of the node: the evaluated fragments, or the dry pass's.
// `defines` are "NAME VALUE" lines for the template's own switches.
std::unique_ptr<Program> makeProgram(NodeContext& c, const std::string& templateName, const std::vector<std::string>& defines = {});

// What a compositor's frame source holds for its main program: made once at evaluation.
struct Drawn {
    std::shared_ptr<GpuContext> gpu;  // keeps the context alive while the source lives
    std::shared_ptr<const Program> made;
    std::shared_ptr<const gl::Program> program;
    BoundData data;
    std::shared_ptr<const GpuVolume> box;  // the primary volume
    Geometry geometry;
    Geometry frame;  // what the view frames: the grid before a rigid error (Volume::framing)
    std::string nodeId;

    // The fragments' uniforms, the time and the data, from texture unit `firstUnit` on.
    void bindFragments(unsigned firstUnit, double time) const
    {
        mgr::bindFragments(*program, made->generated, data, firstUnit, static_cast<float>(time));
    }
};

// Generates, compiles and uploads for the node's `volume` and sinks.
Drawn draw(NodeContext& c, const std::string& templateName, const std::string& vertexName, const std::vector<std::string>& defines = {});

// `mgr validate`: generates and compiles what will run, from the dry pass's fragments.
void compileDry(NodeContext& c, const std::string& templateName, const std::string& vertexName, const std::vector<std::string>& defines = {},
                const std::vector<std::string>& vertexDefines = {});
// `mgr glsl`: the program's source.
std::string glsl(NodeContext& c, const std::string& templateName, const std::vector<std::string>& defines = {});

// The shader files a compositor's programs are made from: its templates and the ray builtins.
std::vector<std::filesystem::path> shaderFiles(const std::vector<std::string>& names);

std::string templateFile(const std::string& name);  // shaders/compositors/<name>.glsl
std::string vertexFile(const std::string& name);    // shaders/compositors/<name>.vert.glsl

}  // namespace mgr::compositor
