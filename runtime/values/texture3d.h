#pragma once
// The solid texture value type: its copy on the GPU (an RGBA16F 3D texture with the texture's
// wrap mode, and GLSL's MgrTexture, shaders/values/texture3d.glsl), its disk record and export.
#include "runtime/engine/value_type.h"
#include "runtime/gl/objects.h"
#include "runtime/model/texture.h"

namespace mgr {

struct GpuTexture3D : GpuData {
    gl::Texture texture;
    glm::vec3 size{1.0f};

    void bind(const gl::Program& program, const std::string& sampler, const std::string& info, unsigned unit) const override;
};

// Needs a current GL context.
std::shared_ptr<GpuTexture3D> uploadTexture3D(const Texture3D& texture);

GLenum glWrap(Wrap wrap);

}  // namespace mgr
