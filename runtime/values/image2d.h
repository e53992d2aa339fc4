#pragma once
// The 2D image value type: its copy on the GPU (a 2D texture and what GLSL's MgrImage says
// about it, shaders/values/image2d.glsl), its disk record and its export.
#include "runtime/engine/value_type.h"
#include "runtime/gl/objects.h"
#include "runtime/model/volume.h"

namespace mgr {

struct GpuImage : GpuData {
    gl::Texture texture;
    glm::vec2 size{1.0f};
    glm::vec2 domain{0.0f, 1.0f};

    void bind(const gl::Program& program, const std::string& sampler, const std::string& info, unsigned unit) const override;
};

// Needs a current GL context.
std::shared_ptr<GpuImage> uploadImage(const Image2D& image);

// The disk cache's record, shared with value types that hold images.
void writeImageRecord(std::ostream& out, const Image2D& image);
void readImageRecord(std::istream& in, Image2D& image);

}  // namespace mgr
