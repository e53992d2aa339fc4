// catalog.scene: x2u, u2x and the object table of a set of medial models.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <algorithm>
#include <cstring>

#include "runtime/model/x2u.h"
#include "runtime/model/catalog.h"
#include "runtime/engine/node_context.h"
#include "runtime/base/progress.h"

namespace mgr {
namespace {

// Without a reference grid: axis-aligned, `spacing` mm, over every shape's collar (t <= 2).
Geometry collarGrid(const std::vector<const MedialModel*>& shapes, double spacing)
{
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const MedialModel* m : shapes)
        for (const auto& row : m->rows)
            for (const auto& s : row.spokes) {
                const glm::vec3 outer = 2.0f * s.tip - s.tail;
                lo = glm::min(lo, glm::min(s.tail, outer));
                hi = glm::max(hi, glm::max(s.tail, outer));
            }
    Geometry g;
    g.spacing = glm::dvec3(spacing);
    g.origin = glm::dvec3(lo);
    g.size = glm::ivec3(glm::ceil(glm::dvec3(hi - lo) / spacing)) + 1;
    return g;
}

std::shared_ptr<Image2D> u2xMap(const std::vector<const MedialModel*>& shapes, int size, bool boundary)
{
    auto map = std::make_shared<Image2D>();
    map->width = size * static_cast<int>(shapes.size());
    map->height = size;
    map->channels = 4;
    map->scalar = ScalarType::F32;
    map->data.resize(static_cast<size_t>(map->width) * static_cast<size_t>(size) * 4 * sizeof(float));
    auto* out = reinterpret_cast<float*>(map->data.data());
    for (size_t o = 0; o < shapes.size(); ++o)
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                const float u = (x + 0.5f) / size, v = (y + 0.5f) / size;
                const glm::vec3 p = boundary ? shapes[o]->boundary(u, v) : shapes[o]->medial(u, v);
                const size_t at = 4 * (static_cast<size_t>(y) * static_cast<size_t>(map->width) + o * static_cast<size_t>(size) + x);
                out[at] = p.x, out[at + 1] = p.y, out[at + 2] = p.z, out[at + 3] = 1.0f;
            }
    return map;
}

// The world points of a u2x map (xyz of RGBA float) carried by a rigid motion with a centre.
void movePoints(Image2D& map, const RigidMotion& motion)
{
    auto* p = reinterpret_cast<float*>(map.data.data());
    for (std::size_t i = 0; i < map.data.size() / (4 * sizeof(float)); ++i) {
        const glm::dvec3 moved = motion.apply(glm::dvec3(p[4 * i], p[4 * i + 1], p[4 * i + 2]), glm::dvec3(0.0));
        for (int k = 0; k < 3; ++k) p[4 * i + k] = static_cast<float>(moved[k]);
    }
}

// A shape none of whose inside lies on the grid is an error (an atlas placed by a broken
// transform, a reference of another patient); one partly off it is a warning.
void requireInside(const NodeContext& c, const std::vector<const MedialModel*>& shapes, const Labels& objects,
                   const Geometry& grid)
{
    std::vector<std::size_t> voxels(shapes.size() + 1, 0);
    for (const auto& [value, count] : objects.histogram())
        if (value > 0 && static_cast<std::size_t>(value) <= shapes.size()) voxels[static_cast<std::size_t>(value)] = count;
    const Bounds box = boundsOf(grid);
    for (std::size_t o = 0; o < shapes.size(); ++o) {
        if (voxels[o + 1] > 0) continue;
        const glm::vec3 centre = shapes[o]->medial(0.5f, 0.25f);
        char text[240];
        std::snprintf(text, sizeof text, "shape '%s' (object %zu, centred near %.0f, %.0f, %.0f mm) lies outside the grid "
                                         "(centre %.0f, %.0f, %.0f mm, radius %.0f mm); were both placed by the same transform?",
                      c.param("shapes")[o].get<std::string>().c_str(), o + 1, centre.x, centre.y, centre.z, box.center.x,
                      box.center.y, box.center.z, box.radius);
        throw c.error("shapes", text);
    }
}

// Each shape once: a shape listed twice would be two objects in one place.
void check(NodeContext& c)
{
    const Json& shapes = c.param("shapes");
    for (std::size_t i = 0; i < shapes.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (shapes[i] == shapes[j])
                throw c.error("shapes." + std::to_string(i), "'" + shapes[i].get<std::string>() + "' is listed twice (also at " +
                                                                 std::to_string(j) + ")");
}

Outputs evaluate(NodeContext& c)
{
    std::vector<const MedialModel*> shapes;
    for (size_t i = 0; i < c.inputCount("shapes"); ++i) shapes.push_back(&c.inputAs<MedialModel>("shapes", i));
    const Geometry geometry = c.has("reference") ? c.inputAs<Volume>("reference").geometry : collarGrid(shapes, c.number("spacing"));
    try {
        checkVolumeSize(geometry.size, 4, ScalarType::U16, "the catalog grid");
    } catch (const IoError& e) {
        throw c.error(c.has("reference") ? "reference" : "spacing", e.what());
    }
    X2UGrid grid(geometry);
    auto catalog = std::make_shared<Catalog>();
    catalog->u2xSize = c.integer("u2x_size");
    Progress progress("catalog " + c.id(), 4.0 * static_cast<double>(shapes.size()));
    for (size_t o = 0; o < shapes.size(); ++o) {
        rasterize(*shapes[o], static_cast<std::uint16_t>(o + 1), c.integer("density"), grid, [&] { progress.advance(); });
        CatalogObject obj{static_cast<int>(o + 1), shapes[o]->name, shapes[o]->kind, static_cast<int>(o) * catalog->u2xSize,
                          paletteColor(static_cast<int>(o + 1))};
        catalog->table.push_back(obj);
    }
    auto objects = std::make_shared<Labels>();
    static_cast<Volume&>(*objects) = Volume::allocate(geometry, shapes.size() > 255 ? ScalarType::U16 : ScalarType::U8);
    finish(grid, *objects);
    auto x2u = std::make_shared<Volume>(std::move(grid.x2u));
    // Known ranges: the full 16-bit scale, and object ids 0..N (scanning 4 x 16 M values costs 0.4 s).
    x2u->range.assign(4, ValueRange{0, kCatalogScale});
    x2u->range[3] = ValueRange{0, static_cast<double>(shapes.size())};
    objects->range.assign(1, ValueRange{0, static_cast<double>(shapes.size())});
    for (const auto& o : catalog->table) objects->table.entries.push_back({o.id, o.name, o.color, std::nullopt});
    requireInside(c, shapes, *objects, geometry);
    auto u2xMedial = u2xMap(shapes, catalog->u2xSize, false);
    auto u2xBoundary = u2xMap(shapes, catalog->u2xSize, true);
    if (const auto motion = c.transform()) {
        RigidMotion shared = *motion;
        shared.center = motion->center.value_or(geometry.centre());
        moveRigidly(*x2u, shared);
        moveRigidly(*objects, shared);
        movePoints(*u2xMedial, shared);
        movePoints(*u2xBoundary, shared);
    }
    catalog->x2u = x2u;
    catalog->objects = objects;
    catalog->u2xMedial = u2xMedial;
    catalog->u2xBoundary = u2xBoundary;
    return {{"catalog", catalog}, {"x2u", x2u}, {"objects", objects},
            {"u2x_medial", catalog->u2xMedial}, {"u2x_boundary", catalog->u2xBoundary}};
}

// A catalog loaded from the disk cache points at its sibling outputs again.
std::optional<Outputs> relink(Outputs out)
{
    const auto* loaded = out.count("catalog") ? dynamic_cast<const Catalog*>(out.at("catalog").get()) : nullptr;
    if (!loaded) return std::nullopt;
    auto c = std::make_shared<Catalog>(*loaded);
    auto sibling = [&](const char* port) { return out.count(port) ? out.at(port) : nullptr; };
    c->x2u = std::dynamic_pointer_cast<const Volume>(sibling("x2u"));
    c->objects = std::dynamic_pointer_cast<const Labels>(sibling("objects"));
    c->u2xMedial = std::dynamic_pointer_cast<const Image2D>(sibling("u2x_medial"));
    c->u2xBoundary = std::dynamic_pointer_cast<const Image2D>(sibling("u2x_boundary"));
    if (!c->x2u || !c->objects || !c->u2xMedial || !c->u2xBoundary) return std::nullopt;
    out["catalog"] = c;
    return out;
}

const NodeRegistration registration{NodeTypeDef{
    .name = "catalog.scene",
    .doc = "The scene catalog: x2u, u2x and the object table of medial models.",
    .inputs = {{"shapes", {MedialModel::kType}, Arity::Many}, {"reference", {Volume::kType, Labels::kType}, Arity::Optional}},
    .outputs = {{"catalog", Catalog::kType, "the whole catalog, for probing and describing"},
                {"x2u", Volume::kType, "4 x uint16: u, v, t/2 in [0, 65535] and the object id"},
                {"objects", Labels::kType, "the object id where t <= 1, with names and colours"},
                {"u2x_medial", Image2D::kType, "RGBA float: world xyz of the medial point, objects side by side along u"},
                {"u2x_boundary", Image2D::kType, "the same for the boundary point"}},
    .fileParams = {},
    .cache = CachePolicy::Disk,
    .check = check,
    .evaluate = evaluate,
    .restore = relink,
}};

}  // namespace
}  // namespace mgr
