// The mesh and medial-model value types: both are kept in the disk cache (a fit takes a few
// hundred milliseconds), meshes export to every format mesh I/O writes, medial models only
// describe themselves (their surfaces are meshes: export those).
#include "runtime/engine/scene_error.h"
#include "runtime/engine/value_type.h"
#include "runtime/io/mesh_io.h"
#include "runtime/model/medial.h"

namespace mgr {
namespace {

using namespace codec;

template <class T> void putVector(std::ostream& out, const std::vector<T>& v)
{
    putBytes(out, v.data(), v.size() * sizeof(T));
}

template <class T> std::vector<T> getVector(std::istream& in, std::uint64_t limit = 1ull << 31)
{
    const auto bytes = get<std::uint64_t>(in);
    if (bytes % sizeof(T) != 0 || bytes > limit) throw IoError("corrupt cache file");
    std::vector<T> v(bytes / sizeof(T));
    in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(bytes));
    checkStream(in);
    return v;
}

void writeMeshRecord(std::ostream& out, const PortValue& value)
{
    const auto& m = static_cast<const Mesh&>(value);
    putVector(out, m.positions);
    putVector(out, m.normals);
    putVector(out, m.triangles);
    putVector(out, m.uvt);
    putVector(out, m.medial);
    std::vector<double> importance;  // empty, or rank, keeps its interior, zoom
    if (m.importance) importance = {double(m.importance->rank), m.importance->keepInterior ? 1.0 : 0.0, m.importance->zoom};
    putVector(out, importance);
}

PortValuePtr readMeshRecord(std::istream& in)
{
    auto m = std::make_shared<Mesh>();
    m->positions = getVector<glm::vec3>(in);
    m->normals = getVector<glm::vec3>(in);
    m->triangles = getVector<glm::uvec3>(in);
    m->uvt = getVector<glm::vec3>(in);
    m->medial = getVector<glm::vec3>(in);
    const auto importance = getVector<double>(in);
    if (importance.size() == 3 && importance[0] >= 1.0 && importance[0] <= 1000.0 && importance[2] >= 0.0 && importance[2] <= 0.9)
        m->importance = Importance{static_cast<int>(importance[0]), importance[1] != 0.0, importance[2]};
    else if (!importance.empty())
        throw IoError("corrupt cache file");
    const std::size_t n = m->positions.size();
    for (const auto& t : m->triangles)
        if (t.x >= n || t.y >= n || t.z >= n) throw IoError("corrupt cache file");
    return m;
}

void writeMedialRecord(std::ostream& out, const PortValue& value)
{
    const auto& m = static_cast<const MedialModel&>(value);
    put<std::uint8_t>(out, static_cast<std::uint8_t>(m.kind));
    put(out, m.grid);
    putString(out, m.name);
    putString(out, m.note);
    put<std::uint32_t>(out, static_cast<std::uint32_t>(m.rows.size()));
    for (const auto& row : m.rows) {
        put(out, row.u);
        putVector(out, row.spokes);
    }
    put<std::uint8_t>(out, m.quality ? 1 : 0);
    if (m.quality) {
        const FitQuality& q = *m.quality;
        put<std::int32_t>(out, q.label);
        for (double v : {q.voxel, q.mean, q.p95, q.max, q.folded, q.mapFolds, q.dice, q.roundTrip}) put(out, v);
    }
}

PortValuePtr readMedialRecord(std::istream& in)
{
    auto m = std::make_shared<MedialModel>();
    m->kind = get<std::uint8_t>(in) ? MedialKind::Tube : MedialKind::Slab;
    m->grid = get<glm::ivec2>(in);
    m->name = getString(in);
    m->note = getString(in);
    const auto rows = get<std::uint32_t>(in);
    if (rows > 65536) throw IoError("corrupt cache file");
    for (std::uint32_t i = 0; i < rows; ++i) {
        MedialRow row;
        row.u = get<float>(in);
        row.spokes = getVector<Spoke>(in, 1ull << 24);
        if (!m->rows.empty() && row.spokes.size() != m->rows.front().spokes.size()) throw IoError("corrupt cache file");
        m->rows.push_back(std::move(row));
    }
    if (get<std::uint8_t>(in)) {
        FitQuality q;
        q.label = get<std::int32_t>(in);
        for (double* v : {&q.voxel, &q.mean, &q.p95, &q.max, &q.folded, &q.mapFolds, &q.dice, &q.roundTrip}) *v = get<double>(in);
        m->quality = q;
    }
    return m;
}

const ValueTypeRegistration meshType{ValueTypeDef{
    .type = Mesh::kType,
    .doc = "triangle mesh with normals; optional per-vertex (u, v, t) and medial position",
    .madeOn = MadeOn::AnyThread,
    .codec = ValueCodec{writeMeshRecord, readMeshRecord},
    .exporter = ValueExport{meshWriteExtensions(),
                            [](const PortValue& v, const std::filesystem::path& file) { writeMesh(static_cast<const Mesh&>(v), file); }},
    .gpu = std::nullopt,
}};

const ValueTypeRegistration medialType{ValueTypeDef{
    .type = MedialModel::kType,
    .doc = "discrete medial model: rows of spokes in (u, v, t), slab or tube",
    .madeOn = MadeOn::AnyThread,
    .codec = ValueCodec{writeMedialRecord, readMedialRecord},
    .exporter = std::nullopt,
    .gpu = std::nullopt,
}};

}  // namespace
}  // namespace mgr
