#include <doctest/doctest.h>

#include <fstream>

#include "runtime/gl/context.h"
#include "runtime/gl/debug.h"
#include "runtime/gl/objects.h"
#include "runtime/engine/scene_error.h"

using namespace mgr;

TEST_CASE("runtime/gl: a headless 4.5 core context")
{
    const gl::Context& c = gl::sharedContext();
    CHECK(c.version().find("4.5") != std::string::npos);
    CHECK(!c.renderer().empty());
    GLint major = 0, profile = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    CHECK(major == 4);
    CHECK((profile & GL_CONTEXT_CORE_PROFILE_BIT) != 0);
}

TEST_CASE("runtime/gl: objects are move-only; a moved-from object deletes nothing")
{
    gl::sharedContext();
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
    gl::sharedContext();
    gl::checkErrors("before");  // start clean
    gl::ScopedNode scope("ct_window");
    glBindTextureUnit(0, 987654321);  // no such texture: GL_INVALID_OPERATION
    CHECK_THROWS_WITH_AS(gl::checkErrors("drawing"), doctest::Contains("node 'ct_window'"), RuntimeError);
    CHECK_NOTHROW(gl::checkErrors("after"));  // errors are reported once
}

TEST_CASE("runtime/gl: a compile error keeps the driver's log")
{
    gl::sharedContext();
    try {
        std::ifstream in(MGR_TEST_DIR "/runtime/gl/broken.frag.glsl");
        const std::string source((std::istreambuf_iterator<char>(in)), {});
        gl::Program({{GL_FRAGMENT_SHADER, source}});
        FAIL("no error");
    } catch (const gl::ShaderError& e) {
        CHECK(e.log().find("undefined_thing") != std::string::npos);
    }
}
