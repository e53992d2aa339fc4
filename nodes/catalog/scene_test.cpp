#include <doctest/doctest.h>

#include <chrono>

#include "runtime/model/x2u.h"
#include "nodes/shape/medial_fit.h"
#include "runtime/model/catalog.h"
#include "tests/support/harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {
const std::string kScene =
    "mgr: 1\nnodes:\n"
    "  ell: {type: image.phantom, kind: ellipsoid, size: [80, 60, 40], spacing: [1, 1, 1],"
    " ellipsoid: {radii: [30, 20, 10], value: 1000}}\n"
    "  slab: {type: shape.medial, fit: {labels: ell.labels, kind: slab, grid: [10, 6]}}\n"
    "  arc: {type: image.phantom, kind: tube, size: [96, 32, 64], spacing: [2, 2, 2]}\n"
    "  tube: {type: shape.medial, fit: {labels: arc.labels, kind: tube, grid: [14, 1], spokes: 16}}\n"
    "  slab_catalog: {type: catalog.scene, shapes: [slab], reference: ell.labels}\n"
    "  tube_catalog: {type: catalog.scene, shapes: [tube], reference: arc.labels}\n"
    "  moved_catalog: {type: catalog.scene, shapes: [slab], reference: ell.labels,"
    " transform: {rotate: [5, -10, 25], translate: [3, -2, 1]}}\n";

struct Built {
    std::unique_ptr<SceneFixture> scene = loadYaml(kScene);
    std::shared_ptr<const Catalog> slab = scene->evaluateAs<Catalog>("slab_catalog");
    std::shared_ptr<const Catalog> tube = scene->evaluateAs<Catalog>("tube_catalog");
    std::shared_ptr<const Labels> ellipsoid = scene->evaluateAs<Labels>("ell.labels");
    std::shared_ptr<const Labels> arc = scene->evaluateAs<Labels>("arc.labels");
};

Built& built()
{
    static Built b;
    return b;
}

// Over the label's interior voxels: the fraction the catalog covers (t <= 2), and the
// fraction whose round trip u2x(x2u(x)) lands within half a voxel.
struct RoundTrip {
    double covered = 0, within = 0;
    size_t voxels = 0;
};

RoundTrip roundTrip(const Catalog& c, const Labels& labels)
{
    RoundTrip r;
    size_t covered = 0, within = 0;
    const float voxel = static_cast<float>(labels.geometry.spacing.x);
    for (int k = 0; k < labels.geometry.size.z; ++k)
        for (int j = 0; j < labels.geometry.size.y; ++j)
            for (int i = 0; i < labels.geometry.size.x; ++i) {
                if (labels.at(labels.index(i, j, k)) == 0) continue;
                ++r.voxels;
                const glm::dvec3 x = labels.geometry.indexToWorld({i, j, k});
                const Catalog::Sample s = c.at(x);
                if (s.object == 0) continue;  // t may exceed 1 a little where the fit is a bit small
                ++covered;
                within += glm::length(c.toWorld(s.object, s.u, s.v, s.t) - glm::vec3(x)) <= 0.5f * voxel;
            }
    r.covered = static_cast<double>(covered) / r.voxels;
    r.within = static_cast<double>(within) / r.voxels;
    return r;
}
}  // namespace

TEST_CASE("nodes/catalog.scene: interior voxels round-trip through x2u and u2x within half a voxel")
{
    for (const auto& [name, catalog, labels] : {std::tuple{std::string("slab"), built().slab, built().ellipsoid},
                                                std::tuple{std::string("tube"), built().tube, built().arc}}) {
        const RoundTrip r = roundTrip(*catalog, *labels);
        MESSAGE(name << ": " << r.voxels << " interior voxels, covered " << 100 * r.covered << " %, round trip within 0.5 voxel "
                     << 100 * r.within << " %");
        CHECK(r.covered >= 0.99);
        CHECK(r.within >= 0.99);
    }
}

TEST_CASE("nodes/catalog.scene: medial points have t near 0, boundary points t near 1")
{
    for (const std::string id : {"slab", "tube"}) {
        CAPTURE(id);
        const auto model = built().scene->evaluateAs<MedialModel>(id);
        const ModelInverse inverse(*model, 4);
        float worstMedial = 0, worstBoundary = 0;
        for (float u = 0.1f; u < 0.91f; u += 0.1f)
            for (float v = 0.03f; v < 1.0f; v += 0.0625f) {
                worstMedial = std::max(worstMedial, inverse.at(model->medial(u, v)).t);
                worstBoundary = std::max(worstBoundary, std::abs(inverse.at(model->boundary(u, v)).t - 1.0f));
            }
        MESSAGE(id << ": largest t on the medial locus " << worstMedial << ", largest |t - 1| on the boundary " << worstBoundary);
        CHECK(worstMedial <= 0.05f);
        CHECK(worstBoundary <= 0.05f);
    }
}

TEST_CASE("nodes/catalog.scene: u grows along the object, a slab's sides are the two halves of v")
{
    const ModelInverse slab(*built().scene->evaluateAs<MedialModel>("slab"), 4);
    float previous = -1;
    for (float x = -26; x <= 26; x += 2) {
        const float u = slab.at({x, 0, 0}).u;
        CHECK(u > previous);
        previous = u;
    }
    const float above = slab.at({5, 3, 5}).v, below = slab.at({5, 3, -5}).v;
    CHECK(above < 0.5f);
    CHECK(below > 0.5f);
    CHECK(built().slab->at({5, 3, 5}).v < 0.5f);  // and so in the voxel grid
}

TEST_CASE("nodes/catalog.scene: the tube's end caps are at u = 0 and u = 1")
{
    const auto tube = built().scene->evaluateAs<MedialModel>("tube");
    const ModelInverse inverse(*tube, 4);
    for (float end : {0.0f, 1.0f}) {
        // Just inside the tip, toward the next row's centre.
        const glm::vec3 tip = tube->boundary(end, 0), inward = tube->medial(end == 0 ? 0.1f : 0.9f, 0);
        const ModelInverse::UVT c = inverse.at(tip + 0.02f * (inward - tip));
        CHECK(std::abs(c.u - end) < 0.03f);
        CHECK(c.t <= 1.0f);
    }
}

TEST_CASE("nodes/catalog.scene: where two collars overlap, the smaller t wins")
{
    const auto slab = built().scene->evaluateAs<MedialModel>("slab");
    MedialModel shifted = *slab;  // the same ellipsoid moved 26 mm up: the collars overlap, not the insides
    for (auto& row : shifted.rows)
        for (auto& s : row.spokes) s.tail.z += 26, s.tip.z += 26;
    Geometry g;
    g.size = {40, 30, 50};
    g.spacing = {2, 2, 2};
    g.origin = {-40, -30, -30};
    X2UGrid grid(g);
    rasterize(*slab, 1, 4, grid);
    rasterize(shifted, 2, 4, grid);
    const ModelInverse a(*slab, 4), b(shifted, 4);
    size_t both = 0, right = 0;
    for (size_t i = 0; i < grid.t.size(); ++i) {
        const glm::vec3 p = glm::vec3(g.indexToWorld({double(i % 40), double((i / 40) % 30), double(i / 1200)}));
        const float ta = a.at(p).t, tb = b.at(p).t;
        if (ta > 2 || tb > 2) continue;
        ++both;
        right += grid.object[i] == (ta < tb ? 1 : 2);
    }
    MESSAGE(both << " voxels in both collars");
    CHECK(both > 100);
    CHECK(right == both);
}

TEST_CASE("nodes/catalog.scene: probe and export through the command line")
{
    TempDir dir;
    writeText(dir / "s.yaml", kScene);
    const std::string scene = (dir / "s.yaml").string();
    const CommandResult probe = runMgr("probe " + scene + " --node slab_catalog --at 0,0,9 --no-cache");
    CHECK(probe.code == 0);
    CHECK(probe.out.find("object 1 (ellipsoid)") != std::string::npos);
    CHECK(probe.out.find("inside") != std::string::npos);
    CHECK(runMgr("export " + scene + " --node slab_catalog.x2u -o " + (dir / "x2u.nrrd").string() + " --no-cache").code == 0);
    const CommandResult u2x = runMgr("export " + scene + " --node slab_catalog.u2x_boundary -o " + (dir / "u2x.png").string() +
                                     " --no-cache");
    CHECK(u2x.code == 0);
    CHECK(std::filesystem::exists(dir / "u2x.png"));
}

TEST_CASE("nodes/catalog.scene: the split mapping round-trips and is continuous across the sheet")
{
    for (float v : {0.0f, 0.1f, 0.49f, 0.5f, 0.51f, 0.9f}) {
        for (float t : {0.0f, 0.3f, 1.0f, 2.0f}) {
            const glm::vec2 qs = splitMapping(v, t), back = unsplitMapping(qs.x, qs.y);
            CHECK(qs.x >= 0);
            CHECK(qs.x <= 1);
            CHECK(qs.y >= 0);
            CHECK(qs.y <= 1);
            CHECK(back.y == doctest::Approx(t));
            if (t > 0) CHECK(back.x == doctest::Approx(v));
        }
    }
    // Top side v and bottom side 1 - v meet on the sheet (t = 0) with the same (q, s).
    CHECK(glm::length(splitMapping(0.2f, 0.0f) - splitMapping(0.8f, 0.0f)) < 1e-6f);
    // And q does not jump at the seam (v = 0 and v = 1).
    CHECK(splitMapping(0.001f, 0.5f).x == doctest::Approx(splitMapping(0.999f, 0.5f).x).epsilon(0.01));
}

TEST_CASE("nodes/catalog.scene: builds are cached on disk by content hash")
{
    TempDir cache;
    SchemaRegistry schemas;
    TempDir dir;
    writeText(dir / "s.yaml", kScene);
    const Scene scene = loadScene(dir / "s.yaml", {}, schemas);
    const Graph graph = Graph::build(scene);
    Evaluator first(schemas, cache.path());
    first.evaluate(scene, graph, {"slab_catalog"});
    Evaluator second(schemas, cache.path());
    second.evaluate(scene, graph, {"slab_catalog"});
    CHECK(second.stats().loaded >= 1);
    const auto a = std::dynamic_pointer_cast<const Catalog>(first.value("slab_catalog"));
    const auto b = std::dynamic_pointer_cast<const Catalog>(second.value("slab_catalog"));
    REQUIRE(b);
    CHECK(b->x2u->data == a->x2u->data);
    CHECK(b->table.at(0).name == a->table.at(0).name);
    CHECK(b->probe(0, 0, 9) == a->probe(0, 0, 9));
    CHECK(b->toWorld(1, 0.5f, 0.25f, 1.0f) == a->toWorld(1, 0.5f, 0.25f, 1.0f));
}

TEST_CASE("nodes/catalog.scene: a shape listed twice, or off the reference grid, is an error at the node")
{
    const std::string head = "mgr: 1\nnodes:\n"
                             "  ell: {type: image.phantom, kind: ellipsoid, size: [40, 30, 20], spacing: [1, 1, 1],"
                             " ellipsoid: {radii: [15, 10, 5], value: 1000}}\n"
                             "  slab: {type: shape.medial, fit: {labels: ell.labels, kind: slab}}\n";
    TempDir dir;
    writeText(dir / "twice.yaml", head + "  cat: {type: catalog.scene, shapes: [slab, slab]}\n");
    const CommandResult twice = runMgr("validate " + (dir / "twice.yaml").string());
    CHECK(twice.code == 2);
    CHECK(twice.err.find("node 'cat'") != std::string::npos);
    CHECK(twice.err.find("'slab' is listed twice") != std::string::npos);
    // A reference grid 500 mm away: none of the shape lies on it.
    SceneError e = expectSceneError(head + "  far: {type: image.phantom, kind: ellipsoid, size: [20, 20, 20],"
                                           " spacing: [1, 1, 1], center: [500, 500, 500],"
                                           " ellipsoid: {center: [500, 500, 500]}}\n"
                                           "  cat: {type: catalog.scene, shapes: [slab], reference: far.labels}\n");
    CHECK(e.nodeId() == "cat");
    CHECK(e.field() == "shapes");
    CHECK(e.message().find("lies outside the grid") != std::string::npos);
}

TEST_CASE("nodes/catalog.scene: a transform carries x2u, the objects and u2x together, without fitting again")
{
    auto& b = built();
    auto moved = b.scene->evaluateAs<Catalog>("moved_catalog");
    const Geometry& g = b.slab->x2u->geometry;
    const RigidMotion motion{{3, -2, 1}, {5, -10, 25}, std::nullopt};
    const glm::dvec3 centre = g.indexToWorld(glm::dvec3(g.size - 1) / 2.0);
    CHECK(moved->objects->geometry.sameGrid(moved->x2u->geometry));
    std::size_t inside = 0;
    double worst = 0;
    for (int k = 2; k < g.size.z; k += 3)
        for (int j = 1; j < g.size.y; j += 3)
            for (int i = 0; i < g.size.x; i += 3) {
                const glm::dvec3 x = g.indexToWorld({i, j, k});
                const Catalog::Sample s0 = b.slab->at(x), s1 = moved->at(motion.apply(x, centre));
                CHECK(s1.object == s0.object);
                if (s0.object == 0) continue;
                ++inside;
                CHECK(std::abs(s1.u - s0.u) < 1e-3f);
                CHECK(std::abs(s1.t - s0.t) < 1e-3f);
                const glm::dvec3 back(b.slab->toWorld(s0.object, s0.u, s0.v, s0.t));
                worst = std::max(worst, glm::length(glm::dvec3(moved->toWorld(s1.object, s1.u, s1.v, s1.t)) - motion.apply(back, centre)));
            }
    CHECK(inside > 100);
    CHECK(worst < 1e-3);
}

TEST_CASE("nodes/catalog.scene: u2x at t = 0 is the medial point and at t = 1 the boundary point, each object in its own columns")
{
    // The seed's U2X maps (notes 2 §4.11): pixel (x, y) of object o's columns holds the model
    // at (u, v) = ((x + 0.5) / size, (y + 0.5) / size), medial in one map and boundary in the
    // other, read back by toWorld exactly at pixel centres; objects side by side along u,
    // u' = (u + o) / N of the whole image.
    auto f = loadYaml(kScene + "  both: {type: catalog.scene, shapes: [slab, tube], u2x_size: 16}\n");
    const auto catalog = f->evaluateAs<Catalog>("both");
    REQUIRE(catalog->table.size() == 2);
    CHECK(catalog->u2xMedial->width == 32);
    CHECK(catalog->u2xMedial->height == 16);
    const MedialModel* models[2] = {built().scene->evaluateAs<MedialModel>("slab").get(), built().scene->evaluateAs<MedialModel>("tube").get()};
    for (int o = 0; o < 2; ++o) {
        CAPTURE(o);
        CHECK(catalog->table[static_cast<size_t>(o)].u2xColumn == 16 * o);
        for (int y = 1; y < 16; y += 3)
            for (int x = 1; x < 16; x += 3) {
                const float u = (x + 0.5f) / 16.0f, v = (y + 0.5f) / 16.0f;
                const int column = 16 * o + x;
                const glm::vec3 medial(catalog->u2xMedial->at(column, y, 0), catalog->u2xMedial->at(column, y, 1), catalog->u2xMedial->at(column, y, 2));
                const glm::vec3 boundary(catalog->u2xBoundary->at(column, y, 0), catalog->u2xBoundary->at(column, y, 1), catalog->u2xBoundary->at(column, y, 2));
                CHECK(glm::length(medial - models[o]->medial(u, v)) < 1e-3f);
                CHECK(glm::length(boundary - models[o]->boundary(u, v)) < 1e-3f);
                CHECK(glm::length(catalog->toWorld(o + 1, u, v, 0.0f) - medial) < 1e-3f);
                CHECK(glm::length(catalog->toWorld(o + 1, u, v, 1.0f) - boundary) < 1e-3f);
                CHECK(glm::length(catalog->toWorld(o + 1, u, v, 0.5f) - 0.5f * (medial + boundary)) < 1e-3f);
            }
    }
}
