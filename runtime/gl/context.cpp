#include "runtime/gl/context.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>
// After epoxy: GLFW must not include its own GL header.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdlib>
#include <string>
#include <vector>

#if defined(__SANITIZE_ADDRESS__)
#define MGR_LEAK_CHECKED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MGR_LEAK_CHECKED 1
#endif
#endif
#ifdef MGR_LEAK_CHECKED
#include <dlfcn.h>
#include <link.h>
#endif

#include "runtime/gl/debug.h"
#include "runtime/gl/objects.h"
#include "runtime/engine/scene_error.h"

namespace mgr::gl {

namespace {

struct Candidate {
    EGLDisplay display;
    const char* name;
};

// NVIDIA's EGL has no surfaceless platform: try its devices first, then Mesa's surfaceless
// platform, then whatever the default display is.
std::vector<Candidate> candidateDisplays()
{
    std::vector<Candidate> out;
    if (epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_EXT_device_enumeration")) {
        EGLDeviceEXT devices[8];
        EGLint count = 0;
        if (eglQueryDevicesEXT(8, devices, &count))
            for (EGLint i = 0; i < count; ++i)
                out.push_back({eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr), "device"});
    }
    if (epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_MESA_platform_surfaceless"))
        out.push_back({eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr), "surfaceless"});
    out.push_back({eglGetDisplay(EGL_DEFAULT_DISPLAY), "default"});
    return out;
}

#ifdef MGR_LEAK_CHECKED
// LeakSanitizer looks at exit, after Mesa has unloaded its driver: the driver's own allocations
// would then have no name to suppress (tools/sanitizers/lsan.supp). In sanitized builds the
// drivers a context loaded stay loaded (RTLD_NODELETE), and only processes that draw load them.
void keepDriversLoaded()
{
    std::vector<std::string> drivers;
    dl_iterate_phdr(
        [](dl_phdr_info* info, size_t, void* out) {
            const std::string name = info->dlpi_name ? info->dlpi_name : "";
            if (name.find("_dri.so") != std::string::npos) static_cast<std::vector<std::string>*>(out)->push_back(name);
            return 0;
        },
        &drivers);
    for (const std::string& d : drivers) dlopen(d.c_str(), RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
}
#else
void keepDriversLoaded() {}
#endif

bool wantDebug()
{
#ifndef NDEBUG
    return true;
#else
    const char* env = std::getenv("MGR_GL_DEBUG");
    return env && *env && std::string(env) != "0";
#endif
}

EGLContext createCoreContext(EGLDisplay display)
{
    const EGLint configAttributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    eglChooseConfig(display, configAttributes, &config, 1, &count);
    const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                                        EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                        EGL_CONTEXT_OPENGL_DEBUG, wantDebug() ? EGL_TRUE : EGL_FALSE, EGL_NONE};
    return eglCreateContext(display, count > 0 ? config : EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, contextAttributes);
}

}  // namespace

std::unique_ptr<Context> Context::headless()
{
    std::string tried;
    for (const Candidate& c : candidateDisplays()) {
        EGLint major = 0, minor = 0;
        if (c.display == EGL_NO_DISPLAY || !eglInitialize(c.display, &major, &minor)) {
            tried += std::string(tried.empty() ? "" : ", ") + c.name + " (no display)";
            continue;
        }
        eglBindAPI(EGL_OPENGL_API);
        EGLContext context = createCoreContext(c.display);
        if (context == EGL_NO_CONTEXT || !eglMakeCurrent(c.display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
            if (context != EGL_NO_CONTEXT) eglDestroyContext(c.display, context);
            eglTerminate(c.display);
            tried += std::string(tried.empty() ? "" : ", ") + c.name + " (no 4.5 core context)";
            continue;
        }
        std::unique_ptr<Context> out(new Context());
        out->display_ = c.display;
        out->context_ = context;
        out->platform_ = c.name;
        out->finish();
        return out;
    }
    throw RuntimeError("no OpenGL 4.5 core context through EGL; tried: " + tried);
}

std::unique_ptr<Context> Context::window(int width, int height, const std::string& title)
{
    if (!glfwInit()) throw RuntimeError("no window: GLFW cannot start (is there a display? try xvfb-run)");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, wantDebug() ? GLFW_TRUE : GLFW_FALSE);
    GLFWwindow* window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (!window) {
        glfwTerminate();
        throw RuntimeError("no window: GLFW cannot make a 4.5 core context");
    }
    glfwMakeContextCurrent(window);
    std::unique_ptr<Context> out(new Context());
    out->window_ = window;
    out->platform_ = "glfw";
    out->finish();
    return out;
}

void Context::finish()
{
    renderer_ = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    version_ = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    keepDriversLoaded();
    if (wantDebug()) installDebugCallback();
    vertices_ = std::make_unique<VertexArray>();
}

Context::~Context()
{
    makeCurrent();
    vertices_.reset();  // GL objects go before the context they belong to
    if (window_) {
        glfwDestroyWindow(static_cast<GLFWwindow*>(window_));
        glfwTerminate();
        return;
    }
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    eglTerminate(display_);
}

void Context::makeCurrent() const
{
    if (window_) glfwMakeContextCurrent(static_cast<GLFWwindow*>(window_));
    else eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_);
}

void Context::present(const Framebuffer& frame) const
{
    if (!window_) return;
    auto* w = static_cast<GLFWwindow*>(window_);
    int width = 0, height = 0;
    glfwGetFramebufferSize(w, &width, &height);
    const glm::ivec2 size = frame.size();
    glBlitNamedFramebuffer(frame.id(), 0, 0, 0, size.x, size.y, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_LINEAR);
    glfwSwapBuffers(w);
    glfwPollEvents();
}

bool Context::windowClosed() const
{
    glfwPollEvents();
    return window_ && glfwWindowShouldClose(static_cast<GLFWwindow*>(window_));
}

}  // namespace mgr::gl
