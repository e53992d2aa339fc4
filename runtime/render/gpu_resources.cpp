#include "runtime/render/gpu_resources.h"

#include <map>

#include "runtime/engine/scene_error.h"

namespace mgr {

namespace {

struct Format {
    GLenum internal;
    GLenum format;
    GLenum type;
    float scale;  // what a texel of 1.0 means in data units
};

// Normalized 16-bit formats keep a CT's precision and still filter linearly.
Format scalarFormat(ScalarType s, bool integerTexture)
{
    if (integerTexture) {
        switch (s) {
        case ScalarType::U8: return {GL_R8UI, GL_RED_INTEGER, GL_UNSIGNED_BYTE, 1};
        case ScalarType::U16: return {GL_R16UI, GL_RED_INTEGER, GL_UNSIGNED_SHORT, 1};
        case ScalarType::I16: return {GL_R16I, GL_RED_INTEGER, GL_SHORT, 1};
        default: return {GL_R32I, GL_RED_INTEGER, GL_INT, 1};
        }
    }
    switch (s) {
    case ScalarType::U8: return {GL_R8, GL_RED, GL_UNSIGNED_BYTE, 255.0f};
    case ScalarType::I8: return {GL_R8_SNORM, GL_RED, GL_BYTE, 127.0f};
    case ScalarType::U16: return {GL_R16, GL_RED, GL_UNSIGNED_SHORT, 65535.0f};
    case ScalarType::I16: return {GL_R16_SNORM, GL_RED, GL_SHORT, 32767.0f};
    default: return {GL_R32F, GL_RED, GL_FLOAT, 1.0f};
    }
}

// 32-bit integers, doubles and vectors go up as float.
std::vector<float> asFloats(const Volume& v)
{
    const size_t c = static_cast<size_t>(v.components);
    std::vector<float> out(v.voxelCount() * c);
    for (size_t i = 0; i < out.size(); ++i) out[i] = static_cast<float>(v.at(i / c, static_cast<int>(i % c)));
    return out;
}

bool nativeUpload(ScalarType s) { return s == ScalarType::U8 || s == ScalarType::I8 || s == ScalarType::U16 || s == ScalarType::I16 || s == ScalarType::F32; }

std::shared_ptr<GpuVolume> upload(const Volume& v, bool labels)
{
    auto gpu = std::make_shared<GpuVolume>();
    const bool single = v.components == 1;
    Format f = scalarFormat(v.scalar, labels);
    static const GLenum floatFormats[] = {GL_R32F, GL_RG16F, GL_RGB16F, GL_RGBA16F};
    static const GLenum unorm16[] = {GL_R16, GL_RG16, GL_RGB16, GL_RGBA16};
    static const GLenum layouts[] = {GL_RED, GL_RG, GL_RGB, GL_RGBA};
    const bool packed16 = !single && v.scalar == ScalarType::U16;  // the catalog's x2u: kept exact
    if (!single) f = {floatFormats[v.components - 1], layouts[v.components - 1], GL_FLOAT, 1.0f};
    if (packed16) f = {unorm16[v.components - 1], layouts[v.components - 1], GL_UNSIGNED_SHORT, 65535.0f};
    std::vector<float> converted;
    const void* data = v.data.data();
    if (!labels && !packed16 && (!single || !nativeUpload(v.scalar))) {
        converted = asFloats(v);
        data = converted.data();
        if (single) f = {GL_R32F, GL_RED, GL_FLOAT, 1.0f};
    }
    if (labels && !isIntegral(v.scalar)) throw RuntimeError("a label volume must be integral");
    gpu->texture = gl::Texture(gl::TextureDesc{GL_TEXTURE_3D, f.internal, v.geometry.size,
                                               labels ? GLenum(GL_NEAREST) : GLenum(GL_LINEAR), GL_CLAMP_TO_EDGE});
    gpu->texture.upload({f.format, f.type, data});
    gpu->worldToTex = glm::mat4(worldToTexture(v.geometry));
    gpu->indexToWorld = glm::mat4(indexToWorld(v.geometry));
    gpu->size = glm::vec3(v.geometry.size);
    gpu->spacing = glm::vec3(v.geometry.spacing);
    gpu->scale = f.scale;
    if (!v.range.empty()) gpu->range = {static_cast<float>(v.range[0].min), static_cast<float>(v.range[0].max)};
    return gpu;
}

std::shared_ptr<GpuImage> upload(const Image2D& image)
{
    auto gpu = std::make_shared<GpuImage>();
    static const GLenum layouts[] = {GL_RED, GL_RG, GL_RGB, GL_RGBA};
    const GLenum layout = layouts[std::min(image.channels, 4) - 1];
    GLenum internal = GL_RGBA32F, type = GL_FLOAT;
    if (image.scalar == ScalarType::U8) internal = GL_RGBA8, type = GL_UNSIGNED_BYTE;
    if (image.scalar == ScalarType::U16) internal = GL_RGBA16, type = GL_UNSIGNED_SHORT;
    gpu->texture = gl::Texture(gl::TextureDesc{GL_TEXTURE_2D, internal, {image.width, image.height, 1}, GL_LINEAR,
                                               GL_CLAMP_TO_EDGE});
    gpu->texture.upload({layout, type, image.data.data()});
    gpu->size = {image.width, image.height};
    if (image.domain) gpu->domain = {static_cast<float>(image.domain->min), static_cast<float>(image.domain->max)};
    return gpu;
}

// A value's GPU copy lives as long as the value: the weak pointer tells a reused address apart.
template <class Gpu> struct Cache {
    std::map<const PortValue*, std::pair<std::weak_ptr<const PortValue>, std::shared_ptr<const Gpu>>> entries;

    template <class Make> std::shared_ptr<const Gpu> get(const std::shared_ptr<const PortValue>& value, Make make)
    {
        for (auto it = entries.begin(); it != entries.end();) it = it->second.first.expired() ? entries.erase(it) : std::next(it);
        auto& entry = entries[value.get()];
        if (!entry.second || entry.first.lock() != value) entry = {value, make()};
        return entry.second;
    }
};

}  // namespace

glm::dmat4 indexToWorld(const Geometry& g)
{
    const glm::dmat3 m = g.direction * glm::dmat3(glm::dvec3(g.spacing.x, 0, 0), glm::dvec3(0, g.spacing.y, 0),
                                                  glm::dvec3(0, 0, g.spacing.z));
    glm::dmat4 out(m);
    out[3] = glm::dvec4(g.origin, 1.0);
    return out;
}

glm::dmat4 worldToTexture(const Geometry& g)
{
    glm::dmat4 indexToTex(1.0);
    for (int a = 0; a < 3; ++a) {
        indexToTex[a][a] = 1.0 / g.size[a];
        indexToTex[3][a] = 0.5 / g.size[a];
    }
    return indexToTex * glm::inverse(indexToWorld(g));
}

Bounds boundsOf(const Geometry& g)
{
    const glm::dmat4 m = indexToWorld(g);
    glm::dvec3 lo(1e300), hi(-1e300);
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 index{corner & 1 ? g.size.x - 0.5 : -0.5, corner & 2 ? g.size.y - 0.5 : -0.5,
                               corner & 4 ? g.size.z - 0.5 : -0.5};
        const glm::dvec3 w = glm::dvec3(m * glm::dvec4(index, 1.0));
        lo = glm::min(lo, w);
        hi = glm::max(hi, w);
    }
    return {0.5 * (lo + hi), 0.5 * glm::length(hi - lo)};
}

std::shared_ptr<const GpuVolume> gpuVolume(const std::shared_ptr<const PortValue>& value)
{
    static Cache<GpuVolume> cache;
    return cache.get(value, [&] {
        const auto* labels = dynamic_cast<const Labels*>(value.get());
        return upload(*dynamic_cast<const Volume*>(value.get()), labels != nullptr);
    });
}

std::shared_ptr<const GpuImage> gpuImage(const std::shared_ptr<const PortValue>& value)
{
    static Cache<GpuImage> cache;
    return cache.get(value, [&] { return upload(*dynamic_cast<const Image2D*>(value.get())); });
}

}  // namespace mgr
