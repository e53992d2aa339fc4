#pragma once
// What the texture and bump fragment tests share: small solid textures with known texels, the
// ellipsoid slab catalogued, and a head-on orthographic camera.
#include <cmath>
#include <memory>
#include <string>

#include "runtime/model/texture.h"
#include "runtime/render/frame.h"

namespace mgr::test {

// The ellipsoid phantom fitted as a slab (a flat object with a top and a bottom), catalogued.
inline const std::string kSlabScene =
    "mgr: 1\nnodes:\n"
    "  ell: {type: image.phantom, kind: ellipsoid, size: [64, 48, 32], spacing: [1, 1, 1],"
    " ellipsoid: {radii: [24, 16, 8], value: 1000}}\n"
    "  slab: {type: shape.medial, fit: {labels: ell.labels, kind: slab, grid: [8, 5]}}\n"
    "  cat: {type: catalog.scene, shapes: [slab], reference: ell.labels}\n";

// A 32^3 texture whose red is its coordinate along `axis` (0 p, 1 q, 2 s), clamped: a ramp.
inline std::shared_ptr<Texture3D> rampTexture(int axis)
{
    auto t = std::make_shared<Texture3D>(Texture3D::allocate({32, 32, 32}, Wrap::Clamp));
    for (int z = 0; z < 32; ++z)
        for (int y = 0; y < 32; ++y)
            for (int x = 0; x < 32; ++x) t->at(x, y, z) = {(glm::vec3(x, y, z)[axis] + 0.5f) / 32.0f, 0.0f, 0.0f, 1.0f};
    return t;
}

// A smooth grey height field: 0.5 + 0.3 sin(2 pi p) + 0.15 cos(2 pi q), one period per 16
// texels, none along s.
inline std::shared_ptr<Texture3D> waveTexture()
{
    auto t = std::make_shared<Texture3D>(Texture3D::allocate({16, 16, 4}, Wrap::Repeat));
    for (int z = 0; z < 4; ++z)
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 16; ++x) {
                const float p = (x + 0.5f) / 16.0f, q = (y + 0.5f) / 16.0f;
                const float r = 0.5f + 0.3f * std::sin(6.2831853f * p) + 0.15f * std::cos(6.2831853f * q);
                t->at(x, y, z) = {r, r, r, 1.0f};
            }
    return t;
}

// One colour everywhere.
inline std::shared_ptr<Texture3D> flatTexture(glm::vec4 texel)
{
    auto t = std::make_shared<Texture3D>(Texture3D::allocate({4, 4, 4}, Wrap::Repeat));
    for (auto& each : t->texels) each = texel;
    return t;
}

// 64 x 64 (or `size`), black, orthographic, 100 mm from the origin, looking along +y.
inline FrameRequest headOn(glm::ivec2 size = {64, 64})
{
    FrameRequest r;
    r.size = size;
    r.background = {0, 0, 0, 1};
    r.camera.projection = Projection::Orthographic;
    r.camera.target = glm::dvec3(0.0);
    r.camera.distance = 100.0;
    return r;
}

}  // namespace mgr::test
