#include "runtime/io/image2d_io.h"

#include <dlfcn.h>

#include <algorithm>
#include <limits>
#include <memory>

#include "runtime/base/limits.h"
#include "runtime/base/paths.h"
#include "runtime/engine/scene_error.h"
#include "runtime/io/oiio/codec.h"

namespace mgr {

namespace {

// The image-file module, loaded once: the build points the executables' run path at it.
const oiio::Codec& codec()
{
    static const oiio::Codec* const loaded = [] {
        void* module = dlopen("libmgr_oiio.so", RTLD_NOW | RTLD_LOCAL);
        if (!module) throw IoError(std::string("cannot load MGR's image-file module: ") + dlerror());
        auto entry = reinterpret_cast<const oiio::Codec* (*)()>(dlsym(module, "mgr_oiio_codec"));
        if (!entry) throw IoError("libmgr_oiio.so has no mgr_oiio_codec: a module from another build?");
        const oiio::Codec* c = entry();
        if (c->abi != oiio::kAbi) throw IoError("libmgr_oiio.so is from another build of MGR (abi " + std::to_string(c->abi) + ")");
        return c;
    }();
    return *loaded;
}

oiio::Format formatOf(ScalarType s)
{
    switch (s) {
    case ScalarType::U8: return oiio::Format::U8;
    case ScalarType::U16: return oiio::Format::U16;
    case ScalarType::F32: return oiio::Format::F32;
    default: break;
    }
    throw IoError(std::string("pictures hold 8-bit, 16-bit or float channels, not ") + scalarName(s));
}

ScalarType scalarOf(oiio::Format f)
{
    return f == oiio::Format::U8 ? ScalarType::U8 : f == oiio::Format::U16 ? ScalarType::U16 : ScalarType::F32;
}

}  // namespace

Image2D readImage2D(const std::filesystem::path& path, PixelRead read)
{
    checkRegularFile(path, UINT64_MAX);
    const oiio::Codec& c = codec();
    oiio::Spec spec;
    std::string error;
    const std::unique_ptr<void, void (*)(void*)> input(c.open(path.string().c_str(), spec, error), c.close);
    if (!input) throw IoError("'" + path.string() + "': cannot read the image: " + error);
    if (spec.width <= 0 || spec.height <= 0 || spec.channels <= 0) throw IoError("'" + path.string() + "': empty image");
    if (spec.depth > 1) throw IoError("'" + path.string() + "': a 3-D image; read it as a volume");
    Image2D image;
    image.width = spec.width;
    image.height = spec.height;
    image.channels = spec.channels;
    image.scalar = read == PixelRead::Float ? ScalarType::F32 : scalarOf(spec.format);
    checkVolumeSize({image.width, image.height, 1}, image.channels, image.scalar, path.string());
    image.data.resize(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) *
                      static_cast<std::size_t>(image.channels) * scalarSize(image.scalar));
    if (!c.read(input.get(), formatOf(image.scalar), image.data.data(), error))
        throw IoError("'" + path.string() + "': cannot read the pixels (truncated?): " + error);
    return image;
}

void writePixels(const std::filesystem::path& path, int width, int height, int channels, ScalarType stored,
                 ScalarType given, const void* pixels)
{
    const oiio::Spec spec{.width = width, .height = height, .depth = 1, .channels = channels, .format = formatOf(stored)};
    const oiio::Format from = formatOf(given);
    const oiio::Codec& c = codec();
    writeThroughTemporary(path, [&](const std::filesystem::path& temp) {
        std::string error;
        if (!c.write(path.string().c_str(), temp.string().c_str(), spec, from, pixels, error))
            throw IoError("'" + path.string() + "': cannot write the image: " + error);
    });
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
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    const bool floats = image.scalar == ScalarType::F32;
    const bool normalize = floats && ext != ".exr" && ext != ".tif" && ext != ".tiff";
    if (!normalize) {
        writePixels(path, image.width, image.height, image.channels, image.scalar, image.scalar, image.data.data());
        return;
    }
    const std::vector<float> values = normalizedChannels(image);
    writePixels(path, image.width, image.height, image.channels, ScalarType::U8, ScalarType::F32, values.data());
}

}  // namespace mgr
