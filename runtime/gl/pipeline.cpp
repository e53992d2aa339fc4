#include "runtime/gl/pipeline.h"

#include "runtime/gl/context.h"

namespace mgr::gl {

namespace {

void apply(const Pipeline& p)
{
    if (p.blend == Blend::PremultipliedOver) {
        glEnable(GL_BLEND);
        glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    } else {
        glDisable(GL_BLEND);
    }
    if (p.depth == Depth::Always) {
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_ALWAYS);
        glDepthMask(GL_TRUE);
    } else {
        glDisable(GL_DEPTH_TEST);
    }
}

void clear(const Clear& c)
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

void draw(const Context& context, const DrawCall& call)
{
    call.target->bind();
    clear(call.clear);
    apply(call.pipeline);
    glUseProgram(call.program->id());
    context.emptyVertices().bind();
    const GLenum mode = call.primitive == Primitive::TriangleStrip ? GL_TRIANGLE_STRIP : GL_TRIANGLES;
    if (call.instances == 1) glDrawArrays(mode, 0, call.vertices);
    else glDrawArraysInstanced(mode, 0, call.vertices, call.instances);
    glBlendFunc(GL_ONE, GL_ZERO);
    glDisable(GL_BLEND);
}

}  // namespace mgr::gl
