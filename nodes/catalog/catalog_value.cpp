// The catalog value type. Its disk record is the object table alone: the maps it points at
// (x2u, objects, u2x) are the catalog node's other outputs, stored beside it, and
// catalog.scene's `restore` links them again after a load.
#include "runtime/engine/scene_error.h"
#include "runtime/engine/value_type.h"
#include "runtime/model/catalog.h"

namespace mgr {
namespace {

void writeCatalog(std::ostream& out, const PortValue& value)
{
    using namespace codec;
    const auto& c = static_cast<const Catalog&>(value);
    put<std::int32_t>(out, c.u2xSize);
    put<std::uint32_t>(out, static_cast<std::uint32_t>(c.table.size()));
    for (const auto& o : c.table) {
        put<std::int32_t>(out, o.id);
        putString(out, o.name);
        put<std::uint8_t>(out, static_cast<std::uint8_t>(o.kind));
        put<std::int32_t>(out, o.u2xColumn);
        put(out, o.color);
    }
}

PortValuePtr readCatalog(std::istream& in)
{
    using namespace codec;
    auto c = std::make_shared<Catalog>();
    c->u2xSize = get<std::int32_t>(in);
    const auto count = get<std::uint32_t>(in);
    if (count > 65535) throw IoError("corrupt cache file");
    c->table.resize(count);
    for (auto& o : c->table) {
        o.id = get<std::int32_t>(in);
        o.name = getString(in);
        o.kind = static_cast<MedialKind>(get<std::uint8_t>(in));
        o.u2xColumn = get<std::int32_t>(in);
        o.color = get<glm::vec4>(in);
    }
    return c;
}

const ValueTypeRegistration catalogType{ValueTypeDef{
    .type = Catalog::kType,
    .doc = "x2u (world -> u, v, t, object), u2x maps per object, and the object table",
    .madeOn = MadeOn::AnyThread,
    .codec = ValueCodec{writeCatalog, readCatalog},
    .exporter = std::nullopt,
    .gpu = std::nullopt,
}};

}  // namespace
}  // namespace mgr
