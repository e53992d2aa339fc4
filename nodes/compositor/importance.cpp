#include "nodes/compositor/importance.h"

#include <algorithm>
#include <cmath>

#include "nodes/compositor/surfaces.h"
#include "runtime/base/paths.h"
#include "runtime/base/text.h"
#include "runtime/gl/debug.h"
#include "runtime/gl/pipeline.h"
#include "runtime/glsl/program_builder.h"
#include "runtime/io/mesh_io.h"

namespace mgr {
namespace {

constexpr unsigned kFieldUnit = 31;  // surface.vert.glsl's field, as the surface pass binds it

// The source for a bound seen from the eye; kept outside the sphere (a zoom that would put it
// inside stops at 1.05 radii), where a perspective can frame it.
glm::dvec3 sourceOutside(const Sphere& bound, const glm::dvec3& eye, double zoom)
{
    glm::dvec3 source = importanceSource(bound.centre, eye, zoom);
    const glm::dvec3 out = source - bound.centre;
    const double least = 1.05 * bound.radius;
    if (glm::length(out) >= least) return source;
    const glm::dvec3 away = glm::length(out) > 0.0 ? glm::normalize(out) : glm::normalize(bound.centre - eye + glm::dvec3(1e-9));
    return bound.centre + least * away;
}

// Clip coordinates to a map's texels: x, y in [0, size) after the divide by w.
glm::dmat4 toTexels()
{
    const double half = kImportanceMapSize / 2.0;
    glm::dmat4 m(1.0);
    m[0][0] = half, m[1][1] = half;
    m[3][0] = half, m[3][1] = half;  // times w: added before the divide
    return m;
}

// One sphere around all the shapes.
Sphere unionBound(const std::vector<ImportantShape>& shapes)
{
    glm::dvec3 lo(1e30), hi(-1e30);
    for (const auto& s : shapes) {
        lo = glm::min(lo, s.bound.centre - glm::dvec3(s.bound.radius));
        hi = glm::max(hi, s.bound.centre + glm::dvec3(s.bound.radius));
    }
    Sphere out{(lo + hi) / 2.0, 0.0};
    for (const auto& s : shapes) out.radius = std::max(out.radius, glm::length(s.bound.centre - out.centre) + s.bound.radius);
    return out;
}

}  // namespace

ImportancePass::ImportancePass(std::shared_ptr<GpuContext> gpu, std::vector<ImportantShape> shapes, std::vector<Flashlight> flashlights,
                               CastShadow shadow)
    : gpu_(std::move(gpu)), shapes_(std::move(shapes)), flashlights_(std::move(flashlights)), shadow_(shadow)
{
    if (shapes_.empty()) return;
    const auto dir = shaderDir() / "compositors";
    mapProgram_ = gpu_->program({{GL_VERTEX_SHADER, withDefines(readFile(dir / "surface.vert.glsl"), {"MGR_FIELD 1"})},
                                 {GL_FRAGMENT_SHADER, readFile(dir / "importance_map.frag.glsl")}});
    const gl::FramebufferDesc desc{{kImportanceMapSize, kImportanceMapSize}, GL_RG32F, false};
    for (size_t k = 0; k < shapes_.size(); ++k) maps_.push_back(std::make_unique<gl::Framebuffer>(desc));
    if (shadow_.on) lightMap_ = std::make_unique<gl::Framebuffer>(desc);
}

void ImportancePass::renderMap(const gl::Framebuffer& target, const glm::dmat4& viewProjection, const glm::dvec3& source,
                               const std::vector<const ImportantShape*>& shapes, double time) const
{
    const gl::Program& p = *mapProgram_;
    gl::clear(target, {glm::vec4(1e30f, 1e30f, 0.0f, 0.0f), std::nullopt});
    p.set("u_view_projection", glm::mat4(viewProjection));
    p.set("u_source", glm::vec3(source));
    p.set("u_time", static_cast<float>(time));
    p.set("u_field", static_cast<int>(kFieldUnit));
    for (const ImportantShape* s : shapes) {
        gl::ScopedNode scope(s->nodeId);
        p.set("u_field_amount", s->field ? s->fieldAmount : 0.0f);
        if (s->field) s->field->bind(p, "u_field", "u_field_info", kFieldUnit);
        gl::draw(gpu_->gl(), {.target = &target, .program = &p, .pipeline = {.blend = gl::Blend::Min},
                              .vertices = s->mesh->indexCount, .mesh = &s->mesh->vertices});
    }
}

void ImportancePass::render(const View& view, double time) const
{
    viewProjections_.clear();
    sources_.clear();
    flashSources_.clear();
    eye_ = glm::vec3(view.eye);
    for (size_t k = 0; k < shapes_.size(); ++k) {
        const ImportantShape& s = shapes_[k];
        const glm::dvec3 source = sourceOutside(s.bound, view.eye, s.importance.zoom);
        const glm::dmat4 vp = shadowViewProjection(source, s.bound);
        renderMap(*maps_[k], vp, source, {&s}, time);
        viewProjections_.emplace_back(toTexels() * vp);
        sources_.emplace_back(source);
    }
    for (const Flashlight& f : flashlights_) flashSources_.emplace_back(importanceSource(f.centre, view.eye, f.importance.zoom));
    if (lightMap_) {
        const Sphere all = unionBound(shapes_);
        std::vector<const ImportantShape*> casters;
        for (const auto& s : shapes_) casters.push_back(&s);
        const glm::dmat4 vp = shadowViewProjection(shadow_.light, all);
        renderMap(*lightMap_, vp, shadow_.light, casters, time);
        lightViewProjection_ = glm::mat4(toTexels() * vp);
    }
    gl::checkErrors("importance maps");
}

void ImportancePass::apply(const gl::Program& p, int rank) const
{
    if (!blank_) {
        blank_ = std::make_unique<gl::Texture>(gl::TextureDesc{GL_TEXTURE_2D, GL_RGBA32F, {1, 1, 1}, GL_NEAREST});
        const float nothing[4] = {1e30f, 1e30f, 0.0f, 0.0f};  // no shape there
        blank_->upload({GL_RGBA, GL_FLOAT, nothing});
    }
    const bool drawn = viewProjections_.size() == shapes_.size();  // render() ran
    p.set("u_imp_count", drawn ? static_cast<int>(shapes_.size()) : 0);
    p.set("u_imp_self_rank", rank);
    p.set("u_imp_eye", eye_);
    for (int k = 0; k < kMaxImportant; ++k) {
        const unsigned unit = kFirstUnit + static_cast<unsigned>(k);
        const std::string at = "[" + std::to_string(k) + "]";
        (drawn && k < static_cast<int>(maps_.size()) ? maps_[static_cast<size_t>(k)]->color() : *blank_).bind(unit);
        p.set("u_imp_map" + at, static_cast<int>(unit));
        if (!drawn || k >= static_cast<int>(shapes_.size())) continue;
        const ImportantShape& s = shapes_[static_cast<size_t>(k)];
        p.set("u_imp_view_projection" + at, viewProjections_[static_cast<size_t>(k)]);
        p.set("u_imp_source" + at, sources_[static_cast<size_t>(k)]);
        p.set("u_imp_rank" + at, s.importance.rank);
        p.set("u_imp_keep" + at, s.importance.keepInterior ? 1 : 0);
    }
    const bool lit = flashSources_.size() == flashlights_.size();
    p.set("u_flash_count", lit ? static_cast<int>(flashlights_.size()) : 0);
    for (size_t k = 0; lit && k < flashlights_.size(); ++k) {
        const Flashlight& f = flashlights_[k];
        const std::string at = "[" + std::to_string(k) + "]";
        p.set("u_flash_sphere" + at, glm::vec4(glm::vec3(f.centre), static_cast<float>(f.radius)));
        p.set("u_flash_source" + at, flashSources_[k]);
        p.set("u_flash_edge" + at, static_cast<float>(f.edge));
        p.set("u_flash_rank" + at, f.importance.rank);
        p.set("u_flash_keep" + at, f.importance.keepInterior ? 1 : 0);
    }
    const unsigned lightUnit = kFirstUnit + kMaxImportant;
    (lightMap_ && drawn ? lightMap_->color() : *blank_).bind(lightUnit);
    p.set("u_light_map", static_cast<int>(lightUnit));
    p.set("u_light_on", lightMap_ && drawn ? 1 : 0);
    p.set("u_light_view_projection", lightViewProjection_);
    p.set("u_light_source", glm::vec3(shadow_.light));
    p.set("u_light_darkness", shadow_.darkness);
    p.set("u_light_bias", 1.0f);
}

std::string ImportancePass::describe() const
{
    std::string out;
    if (!shapes_.empty()) out += std::to_string(shapes_.size()) + " important shape" + (shapes_.size() > 1 ? "s" : "");
    if (!flashlights_.empty()) out += std::string(out.empty() ? "" : ", ") + std::to_string(flashlights_.size()) + " flashlight" + (flashlights_.size() > 1 ? "s" : "");
    if (shadow_.on) out += ", a cast shadow";
    return out;
}

namespace {

// A layer's shape as an important one: its bound grown by the most its field moves it.
ImportantShape fromLayer(const SurfaceLayer& layer, const Importance& importance)
{
    Sphere bound = layer.bound;
    bound.radius += layer.fieldReach;
    return {layer.mesh, importance, bound, layer.field, layer.fieldAmount, layer.nodeId};
}

// The scene's text for the i-th reference of a list parameter.
std::string referenceAt(const NodeContext& c, const std::string& key, size_t i)
{
    const Json& list = c.node().params.contains(key) ? c.node().params.at(key) : Json();
    if (list.is_array() && i < list.size() && list.at(i).is_string()) return list.at(i).get<std::string>();
    if (list.is_string()) return list.get<std::string>();
    return key + "." + std::to_string(i);
}

void addShape(const NodeContext& c, std::vector<ImportantShape>& shapes, ImportantShape shape)
{
    for (const auto& s : shapes)
        if (s.mesh == shape.mesh) return;  // drawn and listed: once
    if (shapes.size() >= static_cast<size_t>(kMaxImportant))
        throw c.error("important", "at most " + std::to_string(kMaxImportant) + " important shapes in one compositor (its surfaces' and its list's)");
    shapes.push_back(std::move(shape));
}

}  // namespace

ImportancePass importancePass(NodeContext& c)
{
    std::vector<ImportantShape> shapes;
    std::vector<Flashlight> flashlights;
    for (size_t i = 0; i < c.inputCount("surfaces"); ++i) {
        const auto* layer = dynamic_cast<const SurfaceLayer*>(c.input("surfaces", i).get());
        if (layer && layer->importance) addShape(c, shapes, fromLayer(*layer, *layer->importance));
    }
    for (size_t i = 0; i < c.inputCount("important"); ++i) {
        const PortValuePtr& value = c.input("important", i);
        const std::string ref = referenceAt(c, "important", i);
        const std::string name = "'" + ref + "'";
        if (const auto* light = dynamic_cast<const Flashlight*>(value.get())) {
            if (flashlights.size() >= static_cast<size_t>(kMaxFlashlights))
                throw c.error("important", "at most " + std::to_string(kMaxFlashlights) + " flashlights in one compositor");
            flashlights.push_back(*light);
        } else if (const auto* layer = dynamic_cast<const SurfaceLayer*>(value.get())) {
            if (!layer->closed) throw c.error("important", name + " draws a surface that is not closed: an important shape must be closed");
            addShape(c, shapes, fromLayer(*layer, layer->importance.value_or(Importance{})));
        } else if (const auto* mesh = dynamic_cast<const Mesh*>(value.get())) {
            if (!isClosed(*mesh)) throw c.error("important", name + " is not closed: an important shape must be closed");
            auto gpuMesh = c.gpu()->cached<GpuMesh>(value, [](const PortValue& v) { return uploadMesh(static_cast<const Mesh&>(v)); });
            addShape(c, shapes, {gpuMesh, mesh->importance.value_or(Importance{}), boundingSphere(*mesh), nullptr, 0.0f, ref});
        }
    }
    CastShadow shadow;
    if (c.has("shadow")) {
        if (shapes.empty()) throw c.error("shadow", "a cast shadow needs important shapes to cast it (surfaces of important shapes, or 'important')");
        shadow = {true, c.vec3("shadow.light"), static_cast<float>(c.number("shadow.darkness"))};
        for (const auto& s : shapes)
            if (glm::length(shadow.light - s.bound.centre) <= 1.05 * s.bound.radius)
                throw c.error("shadow", "the light lies inside (or next to) the important shape '" + s.nodeId + "'; put it outside");
    }
    if (shapes.empty() && flashlights.empty()) return {};
    return ImportancePass(c.gpu(), std::move(shapes), std::move(flashlights), shadow);
}

std::vector<std::string> ImportancePass::defines() const
{
    if (empty()) return {};
    return {"MGR_IMPORTANCE " + std::to_string(shapes_.size()), "MGR_FLASHLIGHTS " + std::to_string(flashlights_.size())};
}

namespace {

// The scene's node a reference ("node" or "node.port") names, or nullptr.
const NodeSpec* referenced(const NodeContext& c, const Json& ref)
{
    if (!ref.is_string()) return nullptr;
    const std::string text = ref.get<std::string>();
    return c.scene().find(text.substr(0, text.find('.')));
}

Json listParam(const NodeContext& c, const std::string& key)
{
    const Json& params = c.node().params;
    return params.contains(key) && params.at(key).is_array() ? params.at(key) : Json::array();
}

// The shape node a reference names: itself, or the one a shader.surface node draws.
const NodeSpec* shapeOf(const NodeContext& c, const NodeSpec* node)
{
    if (node && node->type == "shader.surface" && node->params.contains("mesh")) return referenced(c, node->params.at("mesh"));
    return node;
}

}  // namespace

std::vector<std::string> importanceDefines(const NodeContext& c)
{
    // What importancePass will find, read from the scene's text: the dry pass has no values.
    std::vector<const NodeSpec*> shapes;  // each once, as the pass counts meshes
    int flashlights = 0;
    auto add = [&](const NodeSpec* shape) {
        if (std::find(shapes.begin(), shapes.end(), shape) == shapes.end()) shapes.push_back(shape);
    };
    for (const Json& ref : listParam(c, "surfaces")) {
        const NodeSpec* shape = shapeOf(c, referenced(c, ref));
        if (shape && shape->params.contains("importance")) add(shape);
    }
    for (const Json& ref : listParam(c, "important")) {
        const NodeSpec* node = referenced(c, ref);
        if (node && node->type == "shape.flashlight") ++flashlights;
        else add(shapeOf(c, node));
    }
    if (shapes.empty() && !flashlights) return {};
    return {"MGR_IMPORTANCE " + std::to_string(std::min(static_cast<int>(shapes.size()), kMaxImportant)),
            "MGR_FLASHLIGHTS " + std::to_string(std::min(flashlights, kMaxFlashlights))};
}

}  // namespace mgr

namespace mgr {

std::vector<std::string> layerDefines(const NodeContext& c, const ImportancePass* importance)
{
    std::vector<std::string> out = surfaceDefines(c);
    for (const auto& d : importance ? importance->defines() : importanceDefines(c)) out.push_back(d);
    return out;
}

}  // namespace mgr
