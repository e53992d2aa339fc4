#include "runtime/render/program_state.h"

#include "runtime/base/paths.h"

namespace mgr {

namespace {
glm::vec4 vecOf(const Json& v)
{
    glm::vec4 out(0.0f);
    for (size_t i = 0; i < v.size() && i < 4; ++i) out[static_cast<int>(i)] = v[i].get<float>();
    return out;
}

// A fragment parameter (FragmentParam::glslType) from its scene value.
void setUniform(const gl::Program& p, const UniformSetting& u)
{
    if (u.type == "float") p.set(u.name, u.value.get<float>());
    else if (u.type == "int") p.set(u.name, u.value.get<int>());
    else if (u.type == "bool") p.set(u.name, u.value.get<bool>() ? 1 : 0);
    else if (u.type == "vec2") p.set(u.name, glm::vec2(vecOf(u.value)));
    else if (u.type == "vec3") p.set(u.name, glm::vec3(vecOf(u.value)));
    else if (u.type == "vec4") p.set(u.name, vecOf(u.value));
    else if (u.type == "mat4") p.set(u.name, textureTransform(u.value));
}
}  // namespace

std::string withDefines(const std::string& source, const std::vector<std::string>& defines)
{
    if (defines.empty()) return source;
    const size_t firstLine = source.find('\n');
    if (firstLine == std::string::npos) return source;
    std::string out = source.substr(0, firstLine + 1);
    for (const auto& d : defines) out += "#define " + d + "\n";
    return out + "#line 2\n" + source.substr(firstLine + 1);
}

std::shared_ptr<const gl::Program> compileProgram(GpuContext& gpu, const GeneratedProgram& program, const ProgramRequest& request,
                                                  const std::string& vertexFile, const std::vector<std::string>& vertexDefines)
{
    try {
        return gpu.program({{GL_VERTEX_SHADER, withDefines(readFile(vertexFile), vertexDefines)}, {GL_FRAGMENT_SHADER, program.source}});
    } catch (const gl::ShaderError& e) {
        throw mapShaderError(e.log(), program, request);
    }
}

BoundData uploadData(GpuContext& gpu, const GeneratedProgram& program)
{
    BoundData data;
    for (const auto& s : program.samplers) data.push_back(gpu.upload(s.data));
    return data;
}

void bindFragments(const gl::Program& gl, const GeneratedProgram& program, const BoundData& data, unsigned firstUnit, float time)
{
    for (const auto& u : program.uniforms) setUniform(gl, u);
    gl.set("u_time", time);
    for (size_t i = 0; i < program.samplers.size(); ++i) {
        const auto& s = program.samplers[i];
        data[i]->bind(gl, s.sampler, s.info, firstUnit + static_cast<unsigned>(i));
    }
}

}  // namespace mgr
