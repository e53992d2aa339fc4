#include "runtime/values/texture3d.h"

#include "runtime/engine/scene_error.h"
#include "runtime/io/volume_io.h"

namespace mgr {

namespace {

void writeRecord(std::ostream& out, const Texture3D& t)
{
    using namespace codec;
    put(out, t.size);
    put<std::uint8_t>(out, static_cast<std::uint8_t>(t.wrap));
    putBytes(out, t.texels.data(), t.texels.size() * sizeof(glm::vec4));
}

PortValuePtr readRecord(std::istream& in)
{
    using namespace codec;
    const auto size = get<glm::ivec3>(in);
    const auto wrap = get<std::uint8_t>(in);
    if (wrap > static_cast<std::uint8_t>(Wrap::Clamp)) throw IoError("corrupt cache file");
    auto t = std::make_shared<Texture3D>(Texture3D::allocate(size, static_cast<Wrap>(wrap)));
    const auto bytes = get<std::uint64_t>(in);
    if (bytes != t->texels.size() * sizeof(glm::vec4)) throw IoError("corrupt cache file");
    in.read(reinterpret_cast<char*>(t->texels.data()), static_cast<std::streamsize>(bytes));
    checkStream(in);
    return t;
}

// As a 4-component float volume with 1 mm texels at the origin.
void exportTexture(const PortValue& v, const std::filesystem::path& file)
{
    const auto& t = static_cast<const Texture3D&>(v);
    Geometry g;
    g.size = t.size;
    Volume out = Volume::allocate(g, ScalarType::F32, 4);
    for (std::size_t i = 0; i < t.texels.size(); ++i)
        for (int c = 0; c < 4; ++c) out.set(i, c, t.texels[i][c]);
    writeVolume(out, file);
}

const ValueTypeRegistration textureType{ValueTypeDef{
    .type = Texture3D::kType,
    .doc = "a solid texture: RGBA texels indexed by texture coordinates, one period in [0, 1]^3, with a wrap mode",
    .madeOn = MadeOn::AnyThread,
    .codec = ValueCodec{[](std::ostream& out, const PortValue& v) { writeRecord(out, static_cast<const Texture3D&>(v)); }, readRecord},
    .exporter = ValueExport{{".nrrd", ".nhdr", ".nii", ".nii.gz", ".mha", ".mhd"}, exportTexture},
    .gpu = GpuBinding{"sampler3D", "MgrTexture", "values/texture3d.glsl",
                      [](const PortValue& v) -> std::shared_ptr<const GpuData> { return uploadTexture3D(static_cast<const Texture3D&>(v)); }},
}};

}  // namespace

GLenum glWrap(Wrap wrap)
{
    switch (wrap) {
    case Wrap::Repeat: return GL_REPEAT;
    case Wrap::Mirror: return GL_MIRRORED_REPEAT;
    case Wrap::Clamp: return GL_CLAMP_TO_EDGE;
    }
    return GL_REPEAT;
}

std::shared_ptr<GpuTexture3D> uploadTexture3D(const Texture3D& t)
{
    auto gpu = std::make_shared<GpuTexture3D>();
    gpu->texture = gl::Texture(gl::TextureDesc{GL_TEXTURE_3D, GL_RGBA16F, t.size, GL_LINEAR, glWrap(t.wrap)});
    gpu->texture.upload({GL_RGBA, GL_FLOAT, t.texels.data()});
    gpu->size = glm::vec3(t.size);
    return gpu;
}

void GpuTexture3D::bind(const gl::Program& p, const std::string& sampler, const std::string& info, unsigned unit) const
{
    texture.bind(unit);
    p.set(sampler, static_cast<int>(unit));
    p.set(info + ".size", size);
}

}  // namespace mgr
