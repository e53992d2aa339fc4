// texture.file: a solid texture from a volume file (3D) or an image file (2D, one texel deep).
#include <algorithm>

#include "runtime/engine/node_context.h"
#include "runtime/io/image2d_io.h"
#include "runtime/io/volume_io.h"
#include "runtime/model/texture.h"
#include "runtime/model/volume.h"

namespace mgr {
namespace {

// A texel from 1-4 channel values in [0, 1]: grey, grey + alpha, RGB, RGBA.
glm::vec4 texel(const float* v, int channels)
{
    switch (channels) {
    case 1: return {v[0], v[0], v[0], 1.0f};
    case 2: return {v[0], v[0], v[0], v[1]};
    case 3: return {v[0], v[1], v[2], 1.0f};
    default: return {v[0], v[1], v[2], v[3]};
    }
}

bool isImageFile(const std::filesystem::path& file)
{
    const std::vector<std::string> volumes{".nrrd", ".nhdr", ".nii", ".gz", ".mha", ".mhd"};
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    return std::find(volumes.begin(), volumes.end(), ext) == volumes.end();
}

std::shared_ptr<Texture3D> fromImage(const Image2D& image, Wrap wrap)
{
    auto t = std::make_shared<Texture3D>(Texture3D::allocate({image.width, image.height, 1}, wrap));
    const float scale = unitScale(image.scalar);
    float v[4];
    // Image rows come top first; texture q grows upward, as GL's t does.
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            for (int c = 0; c < image.channels && c < 4; ++c) v[c] = static_cast<float>(image.at(x, y, c)) * scale;
            t->at(x, image.height - 1 - y, 0) = texel(v, image.channels);
        }
    return t;
}

std::shared_ptr<Texture3D> fromVolume(const Volume& volume, Wrap wrap)
{
    auto t = std::make_shared<Texture3D>(Texture3D::allocate(volume.geometry.size, wrap));
    const float scale = unitScale(volume.scalar);
    float v[4];
    for (std::size_t i = 0; i < t->texels.size(); ++i) {
        for (int c = 0; c < volume.components && c < 4; ++c) v[c] = static_cast<float>(volume.at(i, c)) * scale;
        t->texels[i] = texel(v, volume.components);
    }
    return t;
}

Outputs evaluate(NodeContext& c)
{
    const auto file = c.file("file");
    const Wrap wrap = *wrapFromName(c.text("wrap"));
    try {
        auto t = isImageFile(file) ? fromImage(readImage2D(file), wrap) : fromVolume(readVolume(file), wrap);
        return {{"texture", t}};
    } catch (const IoError& e) {
        throw c.error("file", e.what());
    }
}

const NodeRegistration registration{NodeTypeDef{
    .name = "texture.file",
    .doc = "A solid texture from a volume file (3D) or an image file (2D, the same at every depth).",
    .inputs = {},
    .outputs = {{"texture", Texture3D::kType, "RGBA texels in [0, 1], one period in texture coordinates [0, 1]^3"}},
    .fileParams = {"file"},
    .cache = CachePolicy::Memory,
    .check = {},
    .evaluate = evaluate,
}};

}  // namespace
}  // namespace mgr
