#pragma once
// What every compositor does the same way: collect the fragments its sinks name, generate the
// program from its template, and do that without data for `mgr validate` and `mgr glsl`.
#include <filesystem>
#include <memory>
#include <string>

#include "runtime/glsl/program_builder.h"
#include "runtime/engine/node_context.h"

namespace mgr::compositor {

// The sink parameters a compositor may have: color, position, accumulated.
const std::vector<std::string>& sinkNames();

struct Program {
    TemplateDef tmpl;
    ProgramRequest request;  // points at tmpl: a Program stays where it was made
    GeneratedProgram generated;
};

// From the node's evaluated inputs.
std::unique_ptr<Program> liveProgram(NodeContext& c, const std::string& templateName);
// From the fragment nodes' parameters alone, reading no data: for validate and glsl.
std::unique_ptr<Program> dryProgram(NodeContext& c, const std::string& templateName);

// Generates and compiles the dry program: `mgr validate` compiles what will run.
void compileDry(NodeContext& c, const std::string& templateName, const std::string& vertexName);

// The shader files a compositor's programs are made from: its templates and the ray builtins.
std::vector<std::filesystem::path> shaderFiles(const std::vector<std::string>& names);

std::string templateFile(const std::string& name);  // shaders/compositors/<name>.glsl
std::string vertexFile(const std::string& name);    // shaders/compositors/<name>.vert.glsl

}  // namespace mgr::compositor
