#include "runtime/gl/debug.h"

#include <epoxy/gl.h>

#include "runtime/engine/scene_error.h"

namespace mgr::gl {

namespace {
thread_local std::string currentNode;
thread_local std::string firstError;

void GLAPIENTRY onMessage(GLenum, GLenum type, GLuint, GLenum severity, GLsizei, const GLchar* message, const void*)
{
    if (type != GL_DEBUG_TYPE_ERROR && severity != GL_DEBUG_SEVERITY_HIGH) return;
    if (firstError.empty())
        firstError = (currentNode.empty() ? std::string() : "node '" + currentNode + "': ") + message;
}

const char* errorName(GLenum e)
{
    switch (e) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    default: return "GL error";
    }
}
}  // namespace

void installDebugCallback()
{
    if (!epoxy_has_gl_extension("GL_KHR_debug") && epoxy_gl_version() < 43) return;
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(onMessage, nullptr);
}

ScopedNode::ScopedNode(std::string nodeId) : previous_(std::move(currentNode)) { currentNode = std::move(nodeId); }
ScopedNode::~ScopedNode() { currentNode = std::move(previous_); }

void checkErrors(const std::string& what)
{
    std::string message = std::move(firstError);
    firstError.clear();
    const GLenum e = glGetError();
    if (message.empty() && e != GL_NO_ERROR)
        message = (currentNode.empty() ? std::string() : "node '" + currentNode + "': ") + errorName(e);
    while (glGetError() != GL_NO_ERROR) {
    }
    if (!message.empty()) throw RuntimeError(what + ": " + message);
}

}  // namespace mgr::gl
