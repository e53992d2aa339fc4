#include <doctest/doctest.h>

#include <fstream>

#include "runtime/gl/context.h"
#include "runtime/gl/debug.h"
#include "runtime/gl/objects.h"
#include "runtime/engine/scene_error.h"
#include "runtime/gl/pipeline.h"
#include "runtime/render/gpu_context.h"
#include "runtime/base/paths.h"
#include "runtime/values/volume.h"

using namespace mgr;

TEST_CASE("runtime/gl: a headless 4.5 core context")
{
    const auto gpu = GpuContext::shared();
    const gl::Context& c = gpu->gl();
    CHECK(c.version().find("4.5") != std::string::npos);
    CHECK(!c.renderer().empty());
    GLint major = 0, profile = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    CHECK(major == 4);
    CHECK((profile & GL_CONTEXT_CORE_PROFILE_BIT) != 0);
}

TEST_CASE("runtime/gl: objects are move-only, a moved-from object deletes nothing")
{
    const auto gpu = GpuContext::shared();
    gl::Texture a(gl::TextureDesc{GL_TEXTURE_2D, GL_RGBA8, {4, 4, 1}});
    const GLuint id = a.id();
    CHECK(glIsTexture(id));
    gl::Texture b = std::move(a);
    CHECK(a.id() == 0);
    CHECK(b.id() == id);
    {
        gl::Texture c = std::move(b);
    }
    CHECK_FALSE(glIsTexture(id));  // deleted once, by its last owner
}

TEST_CASE("runtime/gl: a GL error is reported with the node that caused it")
{
    const auto gpu = GpuContext::shared();
    gl::checkErrors("before");  // start clean
    gl::ScopedNode scope("ct_window");
    glBindTextureUnit(0, 987654321);  // no such texture: GL_INVALID_OPERATION
    CHECK_THROWS_WITH_AS(gl::checkErrors("drawing"), doctest::Contains("node 'ct_window'"), RuntimeError);
    CHECK_NOTHROW(gl::checkErrors("after"));  // errors are reported once
}

TEST_CASE("runtime/gl: a compile error keeps the driver's log")
{
    const auto gpu = GpuContext::shared();
    try {
        std::ifstream in(MGR_TEST_DIR "/runtime/gl/broken.frag.glsl");
        const std::string source((std::istreambuf_iterator<char>(in)), {});
        gl::Program({{GL_FRAGMENT_SHADER, source}});
        FAIL("no error");
    } catch (const gl::ShaderError& e) {
        CHECK(e.log().find("undefined_thing") != std::string::npos);
    }
}

TEST_CASE("runtime/gl: a program is compiled once per source, another source is another program")
{
    const auto gpu = GpuContext::shared();
    const std::string vertex = readFile(MGR_SOURCE_DIR "/shaders/compositors/fullscreen.vert.glsl");
    const std::string red = readFile(MGR_TEST_DIR "/runtime/gl/constant.frag.glsl");
    std::string green = red;
    green.replace(green.find("vec4(1.0, 0.0, 0.0, 1.0)"), 24, "vec4(0.0, 1.0, 0.0, 1.0)");
    const int before = gpu->programsCompiled();
    const auto a = gpu->program({{GL_VERTEX_SHADER, vertex}, {GL_FRAGMENT_SHADER, red}});
    const auto b = gpu->program({{GL_VERTEX_SHADER, vertex}, {GL_FRAGMENT_SHADER, red}});
    const auto c = gpu->program({{GL_VERTEX_SHADER, vertex}, {GL_FRAGMENT_SHADER, green}});
    CHECK(a == b);
    CHECK(a != c);
    CHECK(gpu->programsCompiled() == before + 2);
}

TEST_CASE("runtime/gl: a draw sets the whole pipeline: blending never leaks into the next draw")
{
    const auto gpu = GpuContext::shared();
    const std::string vertex = readFile(MGR_SOURCE_DIR "/shaders/compositors/fullscreen.vert.glsl");
    const auto half = gpu->program({{GL_VERTEX_SHADER, vertex}, {GL_FRAGMENT_SHADER, readFile(MGR_TEST_DIR "/runtime/gl/half.frag.glsl")}});
    gl::Framebuffer target(gl::FramebufferDesc{{2, 2}, GL_RGBA32F, true});
    const gl::Clear white{glm::vec4(1.0f), 1.0f};
    // Premultiplied over white: 0.25 + (1 - 0.5) * 1 = 0.75.
    gl::draw(gpu->gl(), {.target = &target, .program = half.get(), .pipeline = {.blend = gl::Blend::PremultipliedOver}, .clear = white});
    CHECK(target.readColor()[0] == doctest::Approx(0.75f));
    // The same draw without blending replaces the colour, whatever the draw before left set.
    gl::draw(gpu->gl(), {.target = &target, .program = half.get(), .pipeline = {}, .clear = white});
    CHECK(target.readColor()[0] == doctest::Approx(0.25f));
    CHECK_FALSE(glIsEnabled(GL_BLEND));
}

TEST_CASE("runtime/gl: the context lives while anyone holds it, and its objects go first")
{
    std::weak_ptr<GpuContext> seen;
    GLuint texture = 0;
    {
        const auto gpu = GpuContext::shared();
        seen = gpu;
        CHECK(GpuContext::shared() == gpu);  // one context at a time
        CHECK_THROWS_AS(GpuContext::openWindow(64, 64, "late"), RuntimeError);  // a window comes before any GL work
        auto volume = std::make_shared<Volume>(Volume::allocate(Geometry{{4, 4, 4}, {}, {1, 1, 1}, glm::dmat3(1.0)}, ScalarType::U8));
        const auto copy = gpu->uploadAs<GpuVolume>(volume);
        REQUIRE(copy);
        CHECK(gpu->upload(volume) == copy);  // uploaded once per value
        texture = copy->texture.id();
        CHECK(glIsTexture(texture));
    }
    CHECK(seen.expired());  // its last holder let go: context, uploads and programs are gone
    const auto fresh = GpuContext::shared();  // and the next one is a new context
    CHECK(fresh->gl().version().find("4.5") != std::string::npos);
}
