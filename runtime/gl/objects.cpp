#include "runtime/gl/objects.h"

#include <algorithm>
#include <atomic>

#include <glm/gtc/type_ptr.hpp>

#include "runtime/engine/scene_error.h"

namespace mgr::gl {

namespace {
std::atomic<long> liveHandles{0};
}  // namespace

Handle::Handle(GLuint id, Deleter deleter) : id_(id), deleter_(deleter)
{
    if (id_ && deleter_) ++liveHandles;
}

long Handle::live() { return liveHandles.load(); }

Handle& Handle::operator=(Handle&& other) noexcept
{
    if (this != &other) {
        reset();
        id_ = other.id_;
        deleter_ = other.deleter_;
        other.id_ = 0;
    }
    return *this;
}

void Handle::reset()
{
    if (id_ && deleter_) {
        deleter_(id_);
        --liveHandles;
    }
    id_ = 0;
}

namespace {
void deleteTexture(GLuint id) { glDeleteTextures(1, &id); }
void deleteFramebuffer(GLuint id) { glDeleteFramebuffers(1, &id); }
void deleteProgram(GLuint id) { glDeleteProgram(id); }
void deleteVertexArray(GLuint id) { glDeleteVertexArrays(1, &id); }
void deleteBuffer(GLuint id) { glDeleteBuffers(1, &id); }

GLuint createTexture(GLenum target)
{
    GLuint id = 0;
    glCreateTextures(target, 1, &id);
    return id;
}
}  // namespace

Texture::Texture(const TextureDesc& desc) : handle_(createTexture(desc.target), deleteTexture), desc_(desc)
{
    const GLuint id = handle_.id();
    switch (desc.target) {
    case GL_TEXTURE_1D: glTextureStorage1D(id, 1, desc.internalFormat, desc.size.x); break;
    case GL_TEXTURE_2D: glTextureStorage2D(id, 1, desc.internalFormat, desc.size.x, desc.size.y); break;
    default: glTextureStorage3D(id, 1, desc.internalFormat, desc.size.x, desc.size.y, desc.size.z); break;
    }
    glTextureParameteri(id, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(desc.filter));
    glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(desc.filter));
    for (GLenum axis : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
        glTextureParameteri(id, axis, static_cast<GLint>(desc.wrap));
}

void Texture::upload(const PixelData& p)
{
    const GLuint id = handle_.id();
    // Rows of any width: volumes of odd sizes are not 4-byte aligned.
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    const auto& s = desc_.size;
    switch (desc_.target) {
    case GL_TEXTURE_1D: glTextureSubImage1D(id, 0, 0, s.x, p.format, p.type, p.data); break;
    case GL_TEXTURE_2D: glTextureSubImage2D(id, 0, 0, 0, s.x, s.y, p.format, p.type, p.data); break;
    default: glTextureSubImage3D(id, 0, 0, 0, 0, s.x, s.y, s.z, p.format, p.type, p.data); break;
    }
}

Framebuffer::Framebuffer(const FramebufferDesc& desc)
    : desc_(desc),
      color_(TextureDesc{GL_TEXTURE_2D, desc.colorFormat, {desc.size, 1}, GL_NEAREST, GL_CLAMP_TO_EDGE}),
      depth_(TextureDesc{GL_TEXTURE_2D, GL_DEPTH_COMPONENT32F, {desc.size, 1}, GL_NEAREST, GL_CLAMP_TO_EDGE})
{
    GLuint id = 0;
    glCreateFramebuffers(1, &id);
    handle_ = Handle(id, deleteFramebuffer);
    glNamedFramebufferTexture(id, GL_COLOR_ATTACHMENT0, color_.id(), 0);
    if (desc.depth) glNamedFramebufferTexture(id, GL_DEPTH_ATTACHMENT, depth_.id(), 0);
    if (glCheckNamedFramebufferStatus(id, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw RuntimeError("framebuffer " + std::to_string(desc.size.x) + " x " + std::to_string(desc.size.y) +
                           " is incomplete");
}

void Framebuffer::bind() const
{
    glBindFramebuffer(GL_FRAMEBUFFER, handle_.id());
    glViewport(0, 0, desc_.size.x, desc_.size.y);
}

std::vector<float> Framebuffer::readColor() const
{
    std::vector<float> pixels(static_cast<size_t>(desc_.size.x) * static_cast<size_t>(desc_.size.y) * 4);
    glGetTextureImage(color_.id(), 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(pixels.size() * sizeof(float)),
                      pixels.data());
    return pixels;
}

std::vector<float> Framebuffer::readDepth() const
{
    std::vector<float> depth(static_cast<size_t>(desc_.size.x) * static_cast<size_t>(desc_.size.y));
    glGetTextureImage(depth_.id(), 0, GL_DEPTH_COMPONENT, GL_FLOAT, static_cast<GLsizei>(depth.size() * sizeof(float)),
                      depth.data());
    return depth;
}

namespace {
GLuint compile(const ShaderSource& source)
{
    const GLuint shader = glCreateShader(source.stage);
    const char* text = source.code.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok) return shader;
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<size_t>(std::max(length, 1)), '\0');
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    glDeleteShader(shader);
    log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
    throw ShaderError(log, source.stage);
}
}  // namespace

Program::Program(const std::vector<ShaderSource>& sources) : handle_(glCreateProgram(), deleteProgram)
{
    std::vector<GLuint> shaders;
    try {
        for (const auto& s : sources) shaders.push_back(compile(s));
    } catch (...) {
        for (GLuint s : shaders) glDeleteShader(s);
        throw;
    }
    for (GLuint s : shaders) glAttachShader(handle_.id(), s);
    glLinkProgram(handle_.id());
    for (GLuint s : shaders) {
        glDetachShader(handle_.id(), s);
        glDeleteShader(s);
    }
    GLint ok = 0;
    glGetProgramiv(handle_.id(), GL_LINK_STATUS, &ok);
    if (ok) return;
    GLint length = 0;
    glGetProgramiv(handle_.id(), GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<size_t>(std::max(length, 1)), '\0');
    glGetProgramInfoLog(handle_.id(), length, nullptr, log.data());
    throw ShaderError("link: " + log, 0);
}

GLint Program::location(const std::string& name) const
{
    auto it = locations_.find(name);
    if (it == locations_.end()) it = locations_.emplace(name, glGetUniformLocation(handle_.id(), name.c_str())).first;
    return it->second;
}

void Program::set(const std::string& name, const glm::mat4& m) const
{
    glProgramUniformMatrix4fv(handle_.id(), location(name), 1, GL_FALSE, glm::value_ptr(m));
}

void Program::set(const std::string& name, const glm::mat3& m) const
{
    glProgramUniformMatrix3fv(handle_.id(), location(name), 1, GL_FALSE, glm::value_ptr(m));
}

Buffer::Buffer(const void* data, std::size_t bytes) : bytes_(bytes)
{
    GLuint id = 0;
    glCreateBuffers(1, &id);
    handle_ = Handle(id, deleteBuffer);
    glNamedBufferStorage(id, static_cast<GLsizeiptr>(std::max<std::size_t>(bytes, 1)), data, 0);
}

VertexArray::VertexArray()
{
    GLuint id = 0;
    glCreateVertexArrays(1, &id);
    handle_ = Handle(id, deleteVertexArray);
}

void VertexArray::attribute(GLuint location, const Buffer& buffer, int components)
{
    const GLuint id = handle_.id();
    glEnableVertexArrayAttrib(id, location);
    glVertexArrayVertexBuffer(id, location, buffer.id(), 0, static_cast<GLsizei>(components * sizeof(float)));
    glVertexArrayAttribFormat(id, location, components, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(id, location, location);
    constants_.erase(location);
}

void VertexArray::constant(GLuint location, const glm::vec4& value)
{
    glDisableVertexArrayAttrib(handle_.id(), location);
    constants_[location] = value;
}

void VertexArray::indices(const Buffer& buffer) { glVertexArrayElementBuffer(handle_.id(), buffer.id()); }

void bindWithConstants(const VertexArray& vertices)
{
    vertices.bind();
    for (const auto& [location, v] : vertices.constants_) glVertexAttrib4f(location, v.x, v.y, v.z, v.w);
}

}  // namespace mgr::gl
