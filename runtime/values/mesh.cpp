// The mesh and medial-model value types. Meshes export to every format mesh I/O writes; medial
// models only describe themselves (their surfaces are meshes: export those).
#include "runtime/engine/value_type.h"
#include "runtime/io/mesh_io.h"
#include "runtime/model/medial.h"

namespace mgr {
namespace {

const ValueTypeRegistration meshType{ValueTypeDef{
    .type = Mesh::kType,
    .doc = "triangle mesh with normals; optional per-vertex (u, v, t) and medial position",
    .madeOn = MadeOn::AnyThread,
    .codec = std::nullopt,
    .exporter = ValueExport{meshWriteExtensions(),
                            [](const PortValue& v, const std::filesystem::path& file) { writeMesh(static_cast<const Mesh&>(v), file); }},
    .gpu = std::nullopt,
}};

const ValueTypeRegistration medialType{ValueTypeDef{
    .type = MedialModel::kType,
    .doc = "discrete medial model: rows of spokes in (u, v, t), slab or tube",
    .madeOn = MadeOn::AnyThread,
    .codec = std::nullopt,
    .exporter = std::nullopt,
    .gpu = std::nullopt,
}};

}  // namespace
}  // namespace mgr
