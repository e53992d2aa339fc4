#pragma once
// The GL context and what lives in it: the GPU copies of values (uploaded once per value) and
// the compiled programs (compiled once per source). Its owners are those that hold it: the
// evaluator that ran GL nodes, the frame sources those made, a window; it lives until the last
// of them lets go, and the GL objects it holds go before the context does.
#include <cstdint>
#include <functional>
#include <list>
#include <map>
#include <memory>
#include <string>
#include <typeindex>
#include <vector>

#include "runtime/engine/value_type.h"
#include "runtime/gl/context.h"
#include "runtime/gl/objects.h"

namespace mgr {

struct Frame;

class GpuContext {
public:
    // The live context if there is one, else a new headless one (EGL). MGR renders from one
    // thread and with one context at a time. Throws RuntimeError without GL.
    static std::shared_ptr<GpuContext> shared();
    // A window with its own context, which then is the shared one. Throws RuntimeError when a
    // context already lives (a window must be asked for before any GL work) or there is no display.
    static std::shared_ptr<GpuContext> openWindow(int width, int height, const std::string& title);
    ~GpuContext();
    GpuContext(const GpuContext&) = delete;
    GpuContext& operator=(const GpuContext&) = delete;

    const gl::Context& gl() const { return *context_; }

    // The value's GPU copy through its type's GpuBinding, cached while the value lives.
    std::shared_ptr<const GpuData> upload(const PortValuePtr& value);
    template <class T> std::shared_ptr<const T> uploadAs(const PortValuePtr& value)
    {
        return std::dynamic_pointer_cast<const T>(upload(value));
    }
    // A GPU copy `make` builds from the value (a mesh's vertex arrays), cached like upload's:
    // once per value and copy type while the value lives.
    template <class T> std::shared_ptr<const T> cached(const PortValuePtr& value, const std::function<std::shared_ptr<const T>(const PortValue&)>& make)
    {
        return std::static_pointer_cast<const T>(cachedCopy(value, typeid(T), [&](const PortValue& v) { return make(v); }));
    }

    // The linked program of these sources, compiled once per process while it is among the
    // last kProgramsKept used. Throws gl::ShaderError (not cached).
    std::shared_ptr<const gl::Program> program(const std::vector<gl::ShaderSource>& sources);
    int programsCompiled() const { return compiled_; }
    double compileMs() const { return compileMs_; }  // spent compiling and linking, all programs
    std::size_t uploadsHeld() const { return uploads_.size(); }
    std::size_t programsHeld() const { return programs_.size(); }

    // Shows a frame in the window; a no-op when headless.
    void present(const Frame& frame) const;

    static constexpr std::size_t kProgramsKept = 64;

private:
    explicit GpuContext(std::unique_ptr<gl::Context> context);

    std::shared_ptr<const void> cachedCopy(const PortValuePtr& value, std::type_index kind,
                                           const std::function<std::shared_ptr<const void>(const PortValue&)>& make);

    std::unique_ptr<gl::Context> context_;  // first: destroyed last
    struct Upload {
        std::weak_ptr<const PortValue> value;  // tells a reused address apart
        std::shared_ptr<const void> gpu;
    };
    std::map<std::pair<const PortValue*, std::type_index>, Upload> uploads_;
    std::list<std::pair<std::string, std::shared_ptr<const gl::Program>>> programs_;  // most recent first
    int compiled_ = 0;
    double compileMs_ = 0;
};

}  // namespace mgr
