#include "runtime/values/volume.h"

#include "runtime/engine/scene_error.h"
#include "runtime/io/volume_io.h"

namespace mgr {

namespace {

struct Format {
    GLenum internal;
    GLenum format;
    GLenum type;
    float scale;  // what a texel of 1.0 means in data units
};

// Normalized 16-bit formats keep a CT's precision and still filter linearly.
Format scalarFormat(ScalarType s, bool integerTexture)
{
    if (integerTexture) {
        switch (s) {
        case ScalarType::U8: return {GL_R8UI, GL_RED_INTEGER, GL_UNSIGNED_BYTE, 1};
        case ScalarType::U16: return {GL_R16UI, GL_RED_INTEGER, GL_UNSIGNED_SHORT, 1};
        case ScalarType::I16: return {GL_R16I, GL_RED_INTEGER, GL_SHORT, 1};
        default: return {GL_R32I, GL_RED_INTEGER, GL_INT, 1};
        }
    }
    switch (s) {
    case ScalarType::U8: return {GL_R8, GL_RED, GL_UNSIGNED_BYTE, 255.0f};
    case ScalarType::I8: return {GL_R8_SNORM, GL_RED, GL_BYTE, 127.0f};
    case ScalarType::U16: return {GL_R16, GL_RED, GL_UNSIGNED_SHORT, 65535.0f};
    case ScalarType::I16: return {GL_R16_SNORM, GL_RED, GL_SHORT, 32767.0f};
    default: return {GL_R32F, GL_RED, GL_FLOAT, 1.0f};
    }
}

bool nativeUpload(ScalarType s) { return s == ScalarType::U8 || s == ScalarType::I8 || s == ScalarType::U16 || s == ScalarType::I16 || s == ScalarType::F32; }

std::shared_ptr<GpuVolume> uploadOf(const Volume& v, bool labels)
{
    auto gpu = std::make_shared<GpuVolume>();
    const bool single = v.components == 1;
    Format f = scalarFormat(v.scalar, labels);
    static const GLenum floatFormats[] = {GL_R32F, GL_RG16F, GL_RGB16F, GL_RGBA16F};
    static const GLenum unorm16[] = {GL_R16, GL_RG16, GL_RGB16, GL_RGBA16};
    static const GLenum layouts[] = {GL_RED, GL_RG, GL_RGB, GL_RGBA};
    const bool packed16 = !single && v.scalar == ScalarType::U16;  // the catalog's x2u: kept exact
    if (!single) f = {floatFormats[v.components - 1], layouts[v.components - 1], GL_FLOAT, 1.0f};
    if (packed16) f = {unorm16[v.components - 1], layouts[v.components - 1], GL_UNSIGNED_SHORT, 65535.0f};
    std::vector<float> converted;
    const void* data = v.data.data();
    if (!labels && !packed16 && (!single || !nativeUpload(v.scalar))) {
        converted = v.floats();
        data = converted.data();
        if (single) f = {GL_R32F, GL_RED, GL_FLOAT, 1.0f};
    }
    if (labels && !isIntegral(v.scalar)) throw RuntimeError("a label volume must be integral");
    gpu->texture = gl::Texture(gl::TextureDesc{GL_TEXTURE_3D, f.internal, v.geometry.size,
                                               labels ? GLenum(GL_NEAREST) : GLenum(GL_LINEAR), GL_CLAMP_TO_EDGE});
    gpu->texture.upload({f.format, f.type, data});
    gpu->worldToTex = glm::mat4(worldToTexture(v.geometry));
    gpu->indexToWorld = glm::mat4(indexToWorld(v.geometry));
    gpu->size = glm::vec3(v.geometry.size);
    gpu->spacing = glm::vec3(v.geometry.spacing);
    gpu->scale = f.scale;
    if (!v.range.empty()) gpu->range = {static_cast<float>(v.range[0].min), static_cast<float>(v.range[0].max)};
    return gpu;
}

void writeTable(std::ostream& out, const LabelTable& table)
{
    using namespace codec;
    put<std::uint32_t>(out, static_cast<std::uint32_t>(table.entries.size()));
    for (const auto& e : table.entries) {
        put<std::int32_t>(out, e.value);
        putString(out, e.name);
        put(out, e.color);
        put<std::uint8_t>(out, e.code ? 1 : 0);
        put<std::int32_t>(out, e.code.value_or(0));
    }
}

void readTable(std::istream& in, LabelTable& table)
{
    using namespace codec;
    const auto count = get<std::uint32_t>(in);
    if (count > (1u << 24)) throw IoError("corrupt cache file");
    table.entries.resize(count);
    for (auto& e : table.entries) {
        e.value = get<std::int32_t>(in);
        e.name = getString(in);
        e.color = get<glm::vec4>(in);
        const bool hasCode = get<std::uint8_t>(in);
        const auto code = get<std::int32_t>(in);
        if (hasCode) e.code = code;
    }
}

// ITK writes what its image IO factories know by extension.
const std::vector<std::string> kVolumeFiles{".nrrd", ".nhdr", ".nii", ".nii.gz", ".mha", ".mhd"};

void exportVolume(const PortValue& v, const std::filesystem::path& file) { writeVolume(static_cast<const Volume&>(v), file); }

// A .seg.nrrd gets 3D Slicer's segment keys: names, colours, values, extents.
void exportLabels(const PortValue& v, const std::filesystem::path& file)
{
    const auto& labels = static_cast<const Labels&>(v);
    writeVolume(labels, file, isSegmentationFile(file) ? segmentKeys(labels) : std::map<std::string, std::string>{});
}

// A field's three components, as RGB32F, RGB16F or RGB8 (with a scale and offset) whatever its file held.
std::shared_ptr<const GpuData> uploadField(const PortValue& value)
{
    const auto& field = static_cast<const Field&>(value);
    auto gpu = std::make_shared<GpuVolume>();
    if (field.storage == Field::Storage::Byte) {
        std::vector<std::uint8_t> bytes(field.voxelCount() * 3);
        for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = field.byteAt(i / 3, static_cast<int>(i % 3));
        gpu->texture = gl::Texture(gl::TextureDesc{GL_TEXTURE_3D, GL_RGB8, field.geometry.size, GL_LINEAR, GL_CLAMP_TO_EDGE});
        gpu->texture.upload({GL_RGB, GL_UNSIGNED_BYTE, bytes.data()});
        // A texel t = byte / 255 means (byte - 128) * step mm.
        gpu->scale = static_cast<float>(255.0 * field.byteStep);
        gpu->offset = static_cast<float>(-128.0 * field.byteStep);
    } else {
        const std::vector<float> data = field.floats();
        const bool half = field.storage == Field::Storage::Float16;
        gpu->texture = gl::Texture(gl::TextureDesc{GL_TEXTURE_3D, half ? GLenum(GL_RGB16F) : GLenum(GL_RGB32F), field.geometry.size,
                                                   GL_LINEAR, GL_CLAMP_TO_EDGE});
        gpu->texture.upload({GL_RGB, GL_FLOAT, data.data()});
    }
    gpu->worldToTex = glm::mat4(worldToTexture(field.geometry));
    gpu->indexToWorld = glm::mat4(indexToWorld(field.geometry));
    gpu->size = glm::vec3(field.geometry.size);
    gpu->spacing = glm::vec3(field.geometry.spacing);
    return gpu;
}

std::shared_ptr<const GpuData> uploadAny(const PortValue& v)
{
    return uploadOf(static_cast<const Volume&>(v), v.type() == Labels::kType);
}

const ValueTypeRegistration volumeType{ValueTypeDef{
    .type = Volume::kType,
    .doc = "3D scalar or vector field with its index-to-world transform, value range and units",
    .madeOn = MadeOn::AnyThread,
    .codec = ValueCodec{[](std::ostream& out, const PortValue& v) { writeVolumeRecord(out, static_cast<const Volume&>(v)); },
                        [](std::istream& in) -> PortValuePtr {
                            auto v = std::make_shared<Volume>();
                            readVolumeRecord(in, *v);
                            return v;
                        }},
    .exporter = ValueExport{kVolumeFiles, exportVolume},
    .gpu = GpuBinding{"sampler3D", "MgrVolume", "values/volume.glsl", uploadAny},
}};

const ValueTypeRegistration labelsType{ValueTypeDef{
    .type = Labels::kType,
    .doc = "integer volume of object labels, with names and colours",
    .madeOn = MadeOn::AnyThread,
    .codec = ValueCodec{[](std::ostream& out, const PortValue& v) {
                            const auto& labels = static_cast<const Labels&>(v);
                            writeVolumeRecord(out, labels);
                            writeTable(out, labels.table);
                        },
                        [](std::istream& in) -> PortValuePtr {
                            auto v = std::make_shared<Labels>();
                            readVolumeRecord(in, *v);
                            readTable(in, v->table);
                            return v;
                        }},
    .exporter = ValueExport{kVolumeFiles, exportLabels},
    .gpu = GpuBinding{"usampler3D", "MgrVolume", "values/volume.glsl", uploadAny},
}};

const ValueTypeRegistration fieldType{ValueTypeDef{
    .type = Field::kType,
    .doc = "displacement field: three float components per voxel, world mm, on its own grid",
    .madeOn = MadeOn::AnyThread,
    .codec = ValueCodec{[](std::ostream& out, const PortValue& v) {
                            const auto& field = static_cast<const Field&>(v);
                            writeVolumeRecord(out, field);
                            codec::put<std::uint8_t>(out, static_cast<std::uint8_t>(field.storage));
                            codec::put<double>(out, field.byteStep);
                        },
                        [](std::istream& in) -> PortValuePtr {
                            auto v = std::make_shared<Field>();
                            readVolumeRecord(in, *v);
                            const auto storage = codec::get<std::uint8_t>(in);
                            if (storage > static_cast<std::uint8_t>(Field::Storage::Byte)) throw IoError("corrupt cache file");
                            v->storage = static_cast<Field::Storage>(storage);
                            v->byteStep = codec::get<double>(in);
                            if (v->components != 3 || v->scalar != ScalarType::F32) throw IoError("corrupt cache file");
                            return v;
                        }},
    .exporter = ValueExport{kVolumeFiles, exportVolume},
    .gpu = GpuBinding{"sampler3D", "MgrVolume", "values/volume.glsl", uploadField},
}};

}  // namespace

std::shared_ptr<GpuVolume> uploadVolume(const Volume& v, bool labels) { return uploadOf(v, labels); }

void GpuVolume::bind(const gl::Program& p, const std::string& sampler, const std::string& info, unsigned unit) const
{
    texture.bind(unit);
    p.set(sampler, static_cast<int>(unit));
    p.set(info + ".world_to_tex", worldToTex);
    p.set(info + ".size", size);
    p.set(info + ".spacing", spacing);
    p.set(info + ".scale", scale);
    p.set(info + ".offset", offset);
    p.set(info + ".range", range);
}

namespace {

void putGeometry(std::ostream& out, const Geometry& g)
{
    codec::put(out, g.size);
    codec::put(out, g.origin);
    codec::put(out, g.spacing);
    codec::put(out, g.direction);
}

Geometry getGeometry(std::istream& in)
{
    Geometry g;
    g.size = codec::get<glm::ivec3>(in);
    g.origin = codec::get<glm::dvec3>(in);
    g.spacing = codec::get<glm::dvec3>(in);
    g.direction = codec::get<glm::dmat3>(in);
    return g;
}

}  // namespace

void writeVolumeRecord(std::ostream& out, const Volume& v)
{
    using namespace codec;
    putGeometry(out, v.geometry);
    put<std::int32_t>(out, v.components);
    put<std::uint8_t>(out, static_cast<std::uint8_t>(v.scalar));
    putString(out, v.units);
    put<std::uint8_t>(out, v.window ? 1 : 0);
    if (v.window) put(out, *v.window);
    put<std::uint32_t>(out, static_cast<std::uint32_t>(v.range.size()));
    for (const auto& r : v.range) put(out, r);
    put<std::uint8_t>(out, v.unmoved ? 1 : 0);
    if (v.unmoved) putGeometry(out, *v.unmoved);
    putBytes(out, v.data.data(), v.data.size());
}

void readVolumeRecord(std::istream& in, Volume& v)
{
    using namespace codec;
    v.geometry = getGeometry(in);
    v.components = get<std::int32_t>(in);
    v.scalar = static_cast<ScalarType>(get<std::uint8_t>(in));
    if (v.components < 1 || v.components > 4 || static_cast<int>(v.scalar) > static_cast<int>(ScalarType::F64))
        throw IoError("corrupt cache file");
    v.units = getString(in);
    if (get<std::uint8_t>(in)) v.window = get<Window>(in);
    const auto ranges = get<std::uint32_t>(in);
    if (ranges > 4) throw IoError("corrupt cache file");
    v.range.resize(ranges);
    for (auto& r : v.range) r = get<ValueRange>(in);
    if (get<std::uint8_t>(in)) v.unmoved = getGeometry(in);
    const auto bytes = get<std::uint64_t>(in);
    checkVolumeSize(v.geometry.size, v.components, v.scalar, "cache file");
    if (bytes != v.voxelCount() * static_cast<std::size_t>(v.components) * scalarSize(v.scalar))
        throw IoError("corrupt cache file");
    v.data.resize(bytes);
    in.read(reinterpret_cast<char*>(v.data.data()), static_cast<std::streamsize>(bytes));
    checkStream(in);
}

}  // namespace mgr
