#include "runtime/render/frame.h"

#include <algorithm>
#include <cstring>

#include "runtime/gl/objects.h"
#include "runtime/io/image2d_io.h"
#include "runtime/engine/value_type.h"
#include "runtime/engine/scene_error.h"

namespace mgr {

namespace fs = std::filesystem;

namespace {
// A compositor's frame source holds its program and textures: made on the GL thread.
const ValueTypeRegistration frameType{ValueTypeDef{
    .type = FrameSource::kType,
    .doc = "renders RGBA + depth for a camera",
    .madeOn = MadeOn::GlThread,
    .codec = std::nullopt,
    .exporter = std::nullopt,
    .gpu = std::nullopt,
}};
}  // namespace

std::vector<float> flipRows(const std::vector<float>& pixels, glm::ivec2 size, int channels)
{
    std::vector<float> out(pixels.size());
    const size_t row = static_cast<size_t>(size.x) * static_cast<size_t>(channels);
    for (int y = 0; y < size.y; ++y)
        std::memcpy(&out[static_cast<size_t>(y) * row], &pixels[static_cast<size_t>(size.y - 1 - y) * row],
                    row * sizeof(float));
    return out;
}

Frame frameFrom(const gl::Framebuffer& target)
{
    Frame frame;
    frame.size = target.size();
    frame.rgba = flipRows(target.readColor(), frame.size, 4);
    frame.depth = flipRows(target.readDepth(), frame.size, 1);
    return frame;
}

void writeFrame(const Frame& frame, const fs::path& file)
{
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext != ".png" && ext != ".exr") throw IoError("'" + file.string() + "': write .png or .exr");
    writePixels(file, frame.size.x, frame.size.y, 4, ext == ".png" ? ScalarType::U8 : ScalarType::F32, ScalarType::F32,
                frame.rgba.data());
}

}  // namespace mgr
