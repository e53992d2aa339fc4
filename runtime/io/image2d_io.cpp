#include "runtime/io/image2d_io.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <limits>

#include "runtime/base/limits.h"
#include "runtime/base/paths.h"
#include "runtime/engine/scene_error.h"

namespace mgr {

Image2D readImage2D(const std::filesystem::path& path)
{
    checkRegularFile(path, UINT64_MAX);
    auto input = OIIO::ImageInput::open(path.string());
    if (!input) throw IoError("'" + path.string() + "': cannot read the image: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = input->spec();
    Image2D image;
    image.width = spec.width;
    image.height = spec.height;
    image.channels = spec.nchannels;
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        throw IoError("'" + path.string() + "': empty image");
    if (spec.depth > 1) throw IoError("'" + path.string() + "': a 3-D image; read it as a volume");
    OIIO::TypeDesc type = OIIO::TypeDesc::FLOAT;
    image.scalar = ScalarType::F32;
    if (spec.format == OIIO::TypeDesc::UINT8) {
        type = OIIO::TypeDesc::UINT8;
        image.scalar = ScalarType::U8;
    } else if (spec.format == OIIO::TypeDesc::UINT16) {
        type = OIIO::TypeDesc::UINT16;
        image.scalar = ScalarType::U16;
    }
    checkVolumeSize({image.width, image.height, 1}, image.channels, image.scalar, path.string());
    image.data.resize(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) *
                      static_cast<std::size_t>(image.channels) * scalarSize(image.scalar));
    if (!input->read_image(0, 0, 0, image.channels, type, image.data.data()))
        throw IoError("'" + path.string() + "': cannot read the pixels (truncated?): " + input->geterror());
    return image;
}

namespace {
std::vector<float> normalizedChannels(const Image2D& image)
{
    const size_t n = static_cast<size_t>(image.width) * static_cast<size_t>(image.height);
    std::vector<float> out(n * static_cast<size_t>(image.channels));
    for (int c = 0; c < image.channels; ++c) {
        double lo = std::numeric_limits<double>::max(), hi = std::numeric_limits<double>::lowest();
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x) lo = std::min(lo, image.at(x, y, c)), hi = std::max(hi, image.at(x, y, c));
        const double span = hi > lo ? hi - lo : 1.0;
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x)
                out[(static_cast<size_t>(y) * static_cast<size_t>(image.width) + static_cast<size_t>(x)) * static_cast<size_t>(image.channels) +
                    static_cast<size_t>(c)] = static_cast<float>((image.at(x, y, c) - lo) / span);
    }
    return out;
}
}  // namespace

void writeImage2D(const Image2D& image, const std::filesystem::path& path)
{
    namespace fs = std::filesystem;
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    auto out = OIIO::ImageOutput::create(path.string());
    if (!out) throw IoError("'" + path.string() + "': no image writer for this extension");
    const bool floats = image.scalar == ScalarType::F32;
    const bool normalize = floats && ext != ".exr" && ext != ".tif" && ext != ".tiff";
    std::vector<float> values;
    if (normalize) values = normalizedChannels(image);
    const OIIO::TypeDesc stored = normalize ? OIIO::TypeDesc::UINT8 : floats ? OIIO::TypeDesc::FLOAT
                                  : image.scalar == ScalarType::U16 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8;
    const OIIO::TypeDesc given = normalize || floats ? OIIO::TypeDesc::FLOAT : stored;
    const void* pixels = normalize ? static_cast<const void*>(values.data()) : static_cast<const void*>(image.data.data());
    writeThroughTemporary(path, [&](const fs::path& temp) {
        if (!(out->open(temp.string(), OIIO::ImageSpec(image.width, image.height, image.channels, stored)) &&
              out->write_image(given, pixels) && out->close()))
            throw IoError("'" + path.string() + "': cannot write the image");
    });
}

}  // namespace mgr
