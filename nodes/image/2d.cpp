// image.2d: a 2D image through OpenImageIO.
#include "runtime/io/image2d_io.h"
#include "runtime/engine/node_context.h"
#include "runtime/model/volume.h"

namespace mgr {
namespace {

Outputs evaluate(NodeContext& c)
{
    try {
        return {{"image", std::make_shared<Image2D>(readImage2D(c.file("file")))}};
    } catch (const IoError& e) {
        throw c.error("file", e.what());
    }
}

const NodeRegistration registration{NodeTypeDef{
    .name = "image.2d",
    .doc = "A 2D image (texture, photo, color map).",
    .inputs = {},
    .outputs = {{"image", Image2D::kType, "pixels, channels interleaved, top row first"}},
    .fileParams = {"file"},
    .cache = CachePolicy::Memory,
    .check = {},
    .evaluate = evaluate,
}};

}  // namespace
}  // namespace mgr
