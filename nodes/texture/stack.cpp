// texture.stack: key photos of one size as one RGBA 3D texture (the seed's longitudinal blend,
// L3778-3812): photo k is slice k, so trilinear filtering at s = (k + 0.5) / N is photo k exactly
// and halfway between two slices an even blend of the two.
#include "runtime/engine/node_context.h"
#include "runtime/model/texture.h"
#include "runtime/model/volume.h"

namespace mgr {
namespace {

// Photo `slice` into the stack: grey, grey + alpha, RGB or RGBA to RGBA. Rows stay top first
// (q down from the top row, as Image2D and the cameras have them), unlike texture.file's.
void copySlice(const Image2D& image, int slice, Texture3D& stack)
{
    const float scale = unitScale(image.scalar);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            float v[4] = {0, 0, 0, 1};
            for (int c = 0; c < image.channels && c < 4; ++c) v[c] = static_cast<float>(image.at(x, y, c)) * scale;
            glm::vec4& t = stack.at(x, y, slice);
            if (image.channels <= 2) t = {v[0], v[0], v[0], image.channels == 2 ? v[1] : 1.0f};
            else t = {v[0], v[1], v[2], image.channels == 4 ? v[3] : 1.0f};
        }
}

Outputs evaluate(NodeContext& c)
{
    const std::size_t n = c.inputCount("photos");
    const auto& first = c.inputAs<Image2D>("photos", 0);
    for (std::size_t k = 1; k < n; ++k) {
        const auto& photo = c.inputAs<Image2D>("photos", k);
        if (photo.width != first.width || photo.height != first.height)
            throw c.error("photos." + std::to_string(k),
                          "key photo " + std::to_string(k) + " ('" + c.param("photos").at(k).get<std::string>() + "') is " + std::to_string(photo.width) +
                              " x " + std::to_string(photo.height) + " pixels, the first " + std::to_string(first.width) + " x " +
                              std::to_string(first.height) + ": a stack's photos must be aligned, of one size");
    }
    // Clamped: beyond the first and last key the stack holds them, never wraps to the other end.
    auto stack = std::make_shared<Texture3D>(Texture3D::allocate({first.width, first.height, static_cast<int>(n)}, Wrap::Clamp));
    for (std::size_t k = 0; k < n; ++k) copySlice(c.inputAs<Image2D>("photos", k), static_cast<int>(k), *stack);
    return {{"texture", stack}};
}

const NodeRegistration registration{NodeTypeDef{
    .name = "texture.stack",
    .doc = "Key photos of one size as one RGBA 3D texture: photo k at s = (k + 0.5) / N, for shader.photo's time.",
    .inputs = {{"photos", {Image2D::kType}, Arity::Many}},
    .outputs = {{"texture", Texture3D::kType, "RGBA in [0, 1]; p across, q down from the top row, s through the keys; clamped"}},
    .fileParams = {},
    .cache = CachePolicy::Memory,
    .check = {},
    .evaluate = evaluate,
}};

}  // namespace
}  // namespace mgr
