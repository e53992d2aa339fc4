#pragma once
// An OpenGL 4.5 core context. Headless through EGL (NVIDIA's device platform, else Mesa's
// surfaceless platform, else the default display); rendering then goes to framebuffer objects.
#include <memory>
#include <string>

namespace mgr::gl {

class Framebuffer;
class VertexArray;

class Context {
public:
    // Throws RuntimeError when no 4.5 core context can be made (no GL: exit code 1).
    static std::unique_ptr<Context> headless();
    // A GLFW window with its own 4.5 core context (needs a display: X or Xvfb).
    static std::unique_ptr<Context> window(int width, int height, const std::string& title);
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    void makeCurrent() const;
    bool hasWindow() const { return window_ != nullptr; }
    void* nativeWindow() const { return window_; }  // the GLFWwindow, for the viewer's UI
    // Window only: copies the framebuffer's colour into the window and shows it.
    void present(const Framebuffer& frame) const;
    bool windowClosed() const;  // the user closed it
    const std::string& renderer() const { return renderer_; }  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
    const std::string& version() const { return version_; }
    const std::string& platform() const { return platform_; }  // which EGL platform answered
    // Bound by every draw: vertices come from gl_VertexID. Vertex arrays are per context.
    const VertexArray& emptyVertices() const { return *vertices_; }

private:
    Context() = default;
    void finish();  // after the context is current: names, debug output, the vertex array
    void* display_ = nullptr;  // EGL
    void* context_ = nullptr;  // EGL
    void* window_ = nullptr;   // GLFW
    std::string renderer_, version_, platform_;
    std::unique_ptr<VertexArray> vertices_;
};

}  // namespace mgr::gl
