#pragma once
// Turning a generated program into a GL program with its data bound: compile (once per source,
// mapping driver errors to scene lines), upload the samplers' values once, set the fragments'
// parameter uniforms and bind their data.
#include <memory>
#include <string>
#include <vector>

#include "runtime/gl/objects.h"
#include "runtime/glsl/program_builder.h"
#include "runtime/render/gpu_context.h"

namespace mgr {

// A shader's source with "#define NAME VALUE" lines after its first (the #version) line, and a
// #line directive so that its own lines keep their numbers.
std::string withDefines(const std::string& source, const std::vector<std::string>& defines);

// The program of `program` with the vertex shader `vertexFile` (and those defines), from the
// context's cache. Throws the SceneError mapShaderError makes of a compile or link failure.
std::shared_ptr<const gl::Program> compileProgram(GpuContext& gpu, const GeneratedProgram& program, const ProgramRequest& request,
                                                  const std::string& vertexFile, const std::vector<std::string>& vertexDefines = {});

// The GPU copies of a program's samplers' values, in its sampler order.
using BoundData = std::vector<std::shared_ptr<const GpuData>>;
BoundData uploadData(GpuContext& gpu, const GeneratedProgram& program);

// Sets every fragment parameter uniform and the animation time (u_time, the `time` builtin),
// and binds each sampler's data, from texture unit `firstUnit` on. Done before every draw:
// programs are shared by identical sources.
void bindFragments(const gl::Program& gl, const GeneratedProgram& program, const BoundData& data, unsigned firstUnit, float time);

}  // namespace mgr
