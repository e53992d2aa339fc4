#pragma once
// The volume and labels value types: a volume's copy on the GPU (a 3D texture and what GLSL's
// MgrVolume says about it, shaders/values/volume.glsl), and how both types are cached on disk
// and exported. 16-bit volumes stay 16-bit (normalized textures, scaled back to data units in
// GLSL); labels go up as integer textures, sampled nearest.
#include "runtime/engine/value_type.h"
#include "runtime/gl/objects.h"
#include "runtime/model/volume.h"

namespace mgr {

struct GpuVolume : GpuData {
    gl::Texture texture;
    glm::mat4 worldToTex{1.0f};  // world mm -> [0,1]^3, voxel centres at (i + 0.5) / n
    glm::mat4 indexToWorld{1.0f};
    glm::vec3 size{1.0f};
    glm::vec3 spacing{1.0f};
    float scale = 1.0f;  // data = texel * scale + offset
    float offset = 0.0f;
    glm::vec2 range{0.0f};

    void bind(const gl::Program& program, const std::string& sampler, const std::string& info, unsigned unit) const override;
};

// Needs a current GL context. Throws RuntimeError for labels that are not integral.
std::shared_ptr<GpuVolume> uploadVolume(const Volume& volume, bool labels);

// The disk cache's records, shared with value types that hold volumes.
void writeVolumeRecord(std::ostream& out, const Volume& v);
void readVolumeRecord(std::istream& in, Volume& v);

}  // namespace mgr
