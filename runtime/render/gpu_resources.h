#pragma once
// Images on the GPU, uploaded once per value and shared by every program that samples them.
// 16-bit volumes stay 16-bit (normalized textures, scaled back to data units in GLSL).
#include <memory>

#include "runtime/gl/objects.h"
#include "runtime/model/volume.h"

namespace mgr {

struct GpuVolume {
    gl::Texture texture;
    glm::mat4 worldToTex{1.0f};  // world mm -> [0,1]^3, voxel centres at (i + 0.5) / n
    glm::mat4 indexToWorld{1.0f};
    glm::vec3 size{1.0f};
    glm::vec3 spacing{1.0f};
    float scale = 1.0f;  // data = texel * scale + offset
    float offset = 0.0f;
    glm::vec2 range{0.0f};
};

struct GpuImage {
    gl::Texture texture;
    glm::vec2 size{1.0f};
    glm::vec2 domain{0.0f, 1.0f};
};

// Cached by the value's identity while it lives; needs a current GL context.
std::shared_ptr<const GpuVolume> gpuVolume(const std::shared_ptr<const PortValue>& volume);
std::shared_ptr<const GpuImage> gpuImage(const std::shared_ptr<const PortValue>& image);

glm::dmat4 worldToTexture(const Geometry& g);
glm::dmat4 indexToWorld(const Geometry& g);

// The world-space box of a grid (voxel edges, not centres): centre and bounding radius.
struct Bounds {
    glm::dvec3 center{0.0};
    double radius = 1.0;
};
Bounds boundsOf(const Geometry& g);

}  // namespace mgr
