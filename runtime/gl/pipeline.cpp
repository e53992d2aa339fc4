#include "runtime/gl/pipeline.h"

#include "runtime/gl/context.h"

namespace mgr::gl {

namespace {

void apply(const Pipeline& p)
{
    if (p.blend == Blend::PremultipliedOver) {
        glEnable(GL_BLEND);
        glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    } else if (p.blend == Blend::Min) {
        glEnable(GL_BLEND);
        glBlendEquation(GL_MIN);
    } else {
        glDisable(GL_BLEND);
    }
    if (p.depth == Depth::Always || p.depth == Depth::Less) {
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(p.depth == Depth::Always ? GL_ALWAYS : GL_LESS);
        glDepthMask(GL_TRUE);
    } else {
        glDisable(GL_DEPTH_TEST);
    }
}

void clearBound(const Clear& c)
{
    GLbitfield bits = 0;
    if (c.color) {
        glClearColor(c.color->r, c.color->g, c.color->b, c.color->a);
        bits |= GL_COLOR_BUFFER_BIT;
    }
    if (c.depth) {
        glDepthMask(GL_TRUE);
        glClearDepth(*c.depth);
        bits |= GL_DEPTH_BUFFER_BIT;
    }
    if (bits) glClear(bits);
}

}  // namespace

void clear(const Framebuffer& target, const Clear& c)
{
    target.bind();
    clearBound(c);
}

void draw(const Context& context, const DrawCall& call)
{
    call.target->bind();
    clearBound(call.clear);
    apply(call.pipeline);
    glUseProgram(call.program->id());
    const GLenum mode = call.primitive == Primitive::TriangleStrip ? GL_TRIANGLE_STRIP : GL_TRIANGLES;
    if (call.mesh) {
        bindWithConstants(*call.mesh);
        glDrawElementsInstanced(mode, call.vertices, GL_UNSIGNED_INT, nullptr, call.instances);
    } else {
        context.emptyVertices().bind();
        glDrawArraysInstanced(mode, 0, call.vertices, call.instances);
    }
    glBlendFunc(GL_ONE, GL_ZERO);
    glBlendEquation(GL_FUNC_ADD);
    glDisable(GL_BLEND);
}

}  // namespace mgr::gl
