// image.volume: a volume from a file, in its native voxel type and physical geometry.
#include "runtime/io/volume_io.h"
#include "runtime/engine/node_context.h"
#include "runtime/model/volume.h"

namespace mgr {
namespace {

RawLayout rawLayout(const NodeContext& c)
{
    RawLayout layout;
    layout.size = c.ivec3("raw.size");
    layout.scalar = *scalarFromName(c.text("raw.type"));  // the schema's enum lists only valid names
    layout.components = c.integer("raw.components");
    layout.spacing = c.vec3("raw.spacing");
    layout.origin = c.vec3("raw.origin");
    layout.byteOrder = c.text("raw.byte_order") == "big" ? ByteOrder::Big : ByteOrder::Little;
    const Json& skip = c.param("raw.skip_header");
    if (skip.is_boolean()) layout.headerFromEnd = skip.get<bool>();
    else layout.headerBytes = skip.get<std::uint64_t>();
    return layout;
}

std::string series(const NodeContext& c) { return c.has("series") ? c.text("series") : std::string(); }

// Window and units from the scene win over what the file says.
void applyOverrides(const NodeContext& c, Volume& v)
{
    if (c.has("window")) v.window = Window{c.number("window.center"), c.number("window.width")};
    if (c.has("units")) v.units = c.text("units");
    if (const auto motion = c.transform()) moveRigidly(v, *motion);
}

void check(NodeContext& c)
{
    if (c.has("raw")) {
        const RawLayout layout = rawLayout(c);
        try {
            checkVolumeSize(layout.size, layout.components, layout.scalar, "raw layout");
        } catch (const IoError& e) {
            throw c.error("raw.size", e.what());
        }
    }
    try {
        if (c.has("raw")) rawDataOffset(c.file("file"), rawLayout(c));
        else readVolumeInfo(c.file("file"), series(c));
    } catch (const IoError& e) {
        throw c.error(c.has("series") ? "series" : "file", e.what());
    }
}

Outputs evaluate(NodeContext& c)
{
    auto volume = std::make_shared<Volume>();
    try {
        *volume = c.has("raw") ? readRawVolume(c.file("file"), rawLayout(c)) : readVolume(c.file("file"), series(c));
    } catch (const IoError& e) {
        throw c.error(c.has("series") ? "series" : "file", e.what());
    }
    applyOverrides(c, *volume);
    return {{"volume", volume}};
}

const NodeRegistration registration{NodeTypeDef{
    .name = "image.volume",
    .doc = "A volume from a NIfTI, NRRD, MetaImage, DICOM or raw file.",
    .inputs = {},
    .outputs = {{"volume", Volume::kType, "the voxels with their index-to-world transform"}},
    .fileParams = {"file"},
    .cache = CachePolicy::Memory,
    .check = check,
    .evaluate = evaluate,
}};

}  // namespace
}  // namespace mgr
