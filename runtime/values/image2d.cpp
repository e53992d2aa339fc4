#include "runtime/values/image2d.h"

#include <algorithm>

#include "runtime/engine/scene_error.h"
#include "runtime/io/image2d_io.h"

namespace mgr {

namespace {

const ValueTypeRegistration imageType{ValueTypeDef{
    .type = Image2D::kType,
    .doc = "2D RGBA image: a texture, a photo, a colour map",
    .madeOn = MadeOn::AnyThread,
    .codec = ValueCodec{[](std::ostream& out, const PortValue& v) { writeImageRecord(out, static_cast<const Image2D&>(v)); },
                        [](std::istream& in) -> PortValuePtr {
                            auto image = std::make_shared<Image2D>();
                            readImageRecord(in, *image);
                            return image;
                        }},
    .exporter = ValueExport{{".png", ".exr", ".tif", ".tiff", ".jpg", ".jpeg", ".bmp", ".tga"},
                            [](const PortValue& v, const std::filesystem::path& file) {
                                writeImage2D(static_cast<const Image2D&>(v), file);
                            }},
    .gpu = GpuBinding{"sampler2D", "MgrImage", "values/image2d.glsl",
                      [](const PortValue& v) -> std::shared_ptr<const GpuData> { return uploadImage(static_cast<const Image2D&>(v)); }},
}};

}  // namespace

std::shared_ptr<GpuImage> uploadImage(const Image2D& image)
{
    auto gpu = std::make_shared<GpuImage>();
    static const GLenum layouts[] = {GL_RED, GL_RG, GL_RGB, GL_RGBA};
    const GLenum layout = layouts[std::min(image.channels, 4) - 1];
    GLenum internal = GL_RGBA32F, type = GL_FLOAT;
    if (image.scalar == ScalarType::U8) internal = GL_RGBA8, type = GL_UNSIGNED_BYTE;
    if (image.scalar == ScalarType::U16) internal = GL_RGBA16, type = GL_UNSIGNED_SHORT;
    gpu->texture = gl::Texture(gl::TextureDesc{GL_TEXTURE_2D, internal, {image.width, image.height, 1}, GL_LINEAR,
                                               GL_CLAMP_TO_EDGE});
    gpu->texture.upload({layout, type, image.data.data()});
    gpu->size = {image.width, image.height};
    if (image.domain) gpu->domain = {static_cast<float>(image.domain->min), static_cast<float>(image.domain->max)};
    return gpu;
}

void GpuImage::bind(const gl::Program& p, const std::string& sampler, const std::string& info, unsigned unit) const
{
    texture.bind(unit);
    p.set(sampler, static_cast<int>(unit));
    p.set(info + ".size", size);
    p.set(info + ".domain", domain);
}

void writeImageRecord(std::ostream& out, const Image2D& image)
{
    using namespace codec;
    put<std::int32_t>(out, image.width);
    put<std::int32_t>(out, image.height);
    put<std::int32_t>(out, image.channels);
    put<std::uint8_t>(out, static_cast<std::uint8_t>(image.scalar));
    put<std::uint8_t>(out, image.domain ? 1 : 0);
    if (image.domain) put(out, *image.domain);
    putBytes(out, image.data.data(), image.data.size());
}

void readImageRecord(std::istream& in, Image2D& image)
{
    using namespace codec;
    image.width = get<std::int32_t>(in);
    image.height = get<std::int32_t>(in);
    image.channels = get<std::int32_t>(in);
    image.scalar = static_cast<ScalarType>(get<std::uint8_t>(in));
    if (image.channels < 1 || image.channels > 4 || static_cast<int>(image.scalar) > static_cast<int>(ScalarType::F64))
        throw IoError("corrupt cache file");
    if (get<std::uint8_t>(in)) image.domain = get<ValueRange>(in);
    checkVolumeSize({image.width, image.height, 1}, image.channels, image.scalar, "cache file");
    const auto bytes = get<std::uint64_t>(in);
    if (bytes != static_cast<std::uint64_t>(image.width) * image.height * image.channels * scalarSize(image.scalar))
        throw IoError("corrupt cache file");
    image.data.resize(bytes);
    in.read(reinterpret_cast<char*>(image.data.data()), static_cast<std::streamsize>(bytes));
    checkStream(in);
}

}  // namespace mgr
