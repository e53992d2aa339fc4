#pragma once
// GL objects as move-only values: the constructor creates, the destructor deletes, a
// moved-from object holds 0 and deletes nothing. Each is made from a Desc whose defaults are valid.
#include <epoxy/gl.h>
#include <glm/glm.hpp>

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace mgr::gl {

// The name and its deleter; the base of every object below.
class Handle {
public:
    using Deleter = void (*)(GLuint);
    Handle() = default;
    Handle(GLuint id, Deleter deleter);
    ~Handle() { reset(); }
    // GL objects MGR holds now, over every context: every texture, framebuffer, program and
    // vertex array is a Handle (the viewer's soak benchmark watches this stay flat).
    static long live();
    Handle(Handle&& other) noexcept : id_(other.id_), deleter_(other.deleter_) { other.id_ = 0; }
    Handle& operator=(Handle&& other) noexcept;
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    GLuint id() const { return id_; }
    explicit operator bool() const { return id_ != 0; }

private:
    void reset();
    GLuint id_ = 0;
    Deleter deleter_ = nullptr;
};

struct TextureDesc {
    GLenum target = GL_TEXTURE_2D;
    GLenum internalFormat = GL_RGBA8;
    glm::ivec3 size{1, 1, 1};
    GLenum filter = GL_LINEAR;       // min and mag
    GLenum wrap = GL_CLAMP_TO_EDGE;  // s, t, r
};

// A texture's pixels as given to glTextureSubImage*: layout and data.
struct PixelData {
    GLenum format = GL_RGBA;
    GLenum type = GL_UNSIGNED_BYTE;
    const void* data = nullptr;
};

class Texture {
public:
    explicit Texture(const TextureDesc& desc = {});
    void upload(const PixelData& pixels);
    void bind(GLuint unit) const { glBindTextureUnit(unit, handle_.id()); }
    GLuint id() const { return handle_.id(); }
    const TextureDesc& desc() const { return desc_; }

private:
    Handle handle_;
    TextureDesc desc_;
};

struct FramebufferDesc {
    glm::ivec2 size{1, 1};
    GLenum colorFormat = GL_RGBA32F;
    bool depth = true;  // a depth texture, readable after drawing
};

class Framebuffer {
public:
    explicit Framebuffer(const FramebufferDesc& desc = {});
    void bind() const;
    const Texture& color() const { return color_; }
    const Texture& depth() const { return depth_; }
    glm::ivec2 size() const { return desc_.size; }
    GLuint id() const { return handle_.id(); }
    std::vector<float> readColor() const;  // RGBA float, bottom row first (GL order)
    std::vector<float> readDepth() const;  // [0, 1] window depth, bottom row first

private:
    Handle handle_;
    FramebufferDesc desc_;
    Texture color_;
    Texture depth_;
};

// One stage's source.
struct ShaderSource {
    GLenum stage = GL_FRAGMENT_SHADER;
    std::string code;
};

// A compile or link failure: the driver's log, unchanged, for the caller to map to scene lines.
class ShaderError : public std::runtime_error {
public:
    ShaderError(std::string log, GLenum stage) : std::runtime_error(log), log_(std::move(log)), stage_(stage) {}
    const std::string& log() const { return log_; }
    GLenum stage() const { return stage_; }

private:
    std::string log_;
    GLenum stage_;
};

class Program {
public:
    Program() = default;  // no program: for members assigned later
    explicit Program(const std::vector<ShaderSource>& sources);
    // -1 when the uniform is absent or optimized away: setting it is then a no-op, as in GL.
    GLint location(const std::string& name) const;
    void set(const std::string& name, float v) const { glProgramUniform1f(handle_.id(), location(name), v); }
    void set(const std::string& name, int v) const { glProgramUniform1i(handle_.id(), location(name), v); }
    void set(const std::string& name, unsigned v) const { glProgramUniform1ui(handle_.id(), location(name), v); }
    void set(const std::string& name, const glm::ivec3& v) const { glProgramUniform3i(handle_.id(), location(name), v.x, v.y, v.z); }
    void set(const std::string& name, const glm::vec2& v) const { glProgramUniform2f(handle_.id(), location(name), v.x, v.y); }
    void set(const std::string& name, const glm::vec3& v) const { glProgramUniform3f(handle_.id(), location(name), v.x, v.y, v.z); }
    void set(const std::string& name, const glm::vec4& v) const
    {
        glProgramUniform4f(handle_.id(), location(name), v.x, v.y, v.z, v.w);
    }
    void set(const std::string& name, const glm::mat4& m) const;
    void set(const std::string& name, const glm::mat3& m) const;
    GLuint id() const { return handle_.id(); }

private:
    Handle handle_;
    mutable std::map<std::string, GLint> locations_;
};

// Immutable GPU memory (glNamedBufferStorage) filled once: vertex attributes, indices.
class Buffer {
public:
    Buffer() = default;  // no buffer: for members assigned later
    Buffer(const void* data, std::size_t bytes);
    GLuint id() const { return handle_.id(); }
    std::size_t bytes() const { return bytes_; }

private:
    Handle handle_;
    std::size_t bytes_ = 0;
};

// A vertex array. Empty, the ray caster and slice planes generate vertices from gl_VertexID;
// with attributes (one tightly packed float buffer each) and indices, it draws a mesh.
class VertexArray {
public:
    VertexArray();
    void bind() const { glBindVertexArray(handle_.id()); }
    // Attribute `location` reads `components` floats per vertex from `buffer`.
    void attribute(GLuint location, const Buffer& buffer, int components);
    // Attribute `location` has this value at every vertex (no buffer).
    void constant(GLuint location, const glm::vec4& value);
    void indices(const Buffer& buffer);

private:
    Handle handle_;
    std::map<GLuint, glm::vec4> constants_;  // set as the vertex array is bound: not VAO state
    friend void bindWithConstants(const VertexArray& vertices);
};

// Binds the vertex array and sets its constant attributes (GL keeps those outside the array).
void bindWithConstants(const VertexArray& vertices);

}  // namespace mgr::gl
