#include "runtime/render/gpu_context.h"

#include <chrono>

#include "runtime/engine/scene_error.h"
#include "runtime/render/frame.h"

namespace mgr {

namespace {
// Not an owner: the contexts' owners hold them; this only finds the live one.
std::weak_ptr<GpuContext>& live()
{
    static std::weak_ptr<GpuContext> context;
    return context;
}
}  // namespace

GpuContext::GpuContext(std::unique_ptr<gl::Context> context) : context_(std::move(context)) {}

GpuContext::~GpuContext()
{
    context_->makeCurrent();
    uploads_.clear();
    programs_.clear();
}

std::shared_ptr<GpuContext> GpuContext::shared()
{
    if (auto context = live().lock()) return context;
    std::shared_ptr<GpuContext> context(new GpuContext(gl::Context::headless()));
    live() = context;
    return context;
}

std::shared_ptr<GpuContext> GpuContext::openWindow(int width, int height, const std::string& title)
{
    if (!live().expired()) throw RuntimeError("a window must be asked for before any GL work");
    std::shared_ptr<GpuContext> context(new GpuContext(gl::Context::window(width, height, title)));
    live() = context;
    return context;
}

std::shared_ptr<const void> GpuContext::cachedCopy(const PortValuePtr& value, std::type_index kind,
                                                   const std::function<std::shared_ptr<const void>(const PortValue&)>& make)
{
    for (auto it = uploads_.begin(); it != uploads_.end();) it = it->second.value.expired() ? uploads_.erase(it) : std::next(it);
    Upload& entry = uploads_[{value.get(), kind}];
    if (!entry.gpu || entry.value.lock() != value) entry = {value, make(*value)};
    return entry.gpu;
}

std::shared_ptr<const GpuData> GpuContext::upload(const PortValuePtr& value)
{
    return cached<GpuData>(value, [](const PortValue& v) {
        const ValueTypeDef& def = valueType(v.type());
        if (!def.gpu) throw RuntimeError(std::string("a ") + def.type.name() + " has no GPU binding");
        return def.gpu->upload(v);
    });
}

std::shared_ptr<const gl::Program> GpuContext::program(const std::vector<gl::ShaderSource>& sources)
{
    std::string key;  // the sources themselves: no hash collision can hand out a wrong program
    for (const auto& s : sources) key += std::to_string(s.stage) + "\n" + s.code + "\n";
    for (auto it = programs_.begin(); it != programs_.end(); ++it)
        if (it->first == key) {
            programs_.splice(programs_.begin(), programs_, it);
            return programs_.front().second;
        }
    const auto start = std::chrono::steady_clock::now();
    auto made = std::make_shared<const gl::Program>(sources);
    compileMs_ += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    ++compiled_;
    programs_.emplace_front(key, made);
    if (programs_.size() > kProgramsKept) programs_.pop_back();
    return made;
}

void GpuContext::present(const Frame& frame) const
{
    if (!context_->hasWindow()) return;
    gl::Framebuffer target(gl::FramebufferDesc{frame.size, GL_RGBA32F, false});
    const std::vector<float> rows = flipRows(frame.rgba, frame.size, 4);
    glTextureSubImage2D(target.color().id(), 0, 0, 0, frame.size.x, frame.size.y, GL_RGBA, GL_FLOAT, rows.data());
    context_->present(target);
}

}  // namespace mgr
