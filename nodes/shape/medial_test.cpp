#include <doctest/doctest.h>

#include <fstream>

#include "nodes/shape/fit_quality.h"
#include "nodes/shape/m3d.h"
#include "nodes/shape/medial_fit.h"
#include "runtime/model/catalog.h"
#include "tests/support/harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {
// An ellipsoid slab (30 x 20 x 10 mm semi-axes, thin along z) and the phantom's curved tube.
const std::string kPhantoms =
    "mgr: 1\nnodes:\n"
    "  ell: {type: image.phantom, kind: ellipsoid, size: [80, 60, 40], spacing: [1, 1, 1],"
    " ellipsoid: {radii: [30, 20, 10], value: 1000}}\n"
    "  slab: {type: shape.medial, fit: {labels: ell.labels, kind: slab, grid: [10, 6]}}\n"
    "  arc: {type: image.phantom, kind: tube}\n"
    "  tube: {type: shape.medial, fit: {labels: arc.labels, kind: tube, grid: [14, 1], spokes: 16}}\n";

struct Fitted {
    std::unique_ptr<SceneFixture> scene = loadYaml(kPhantoms);
    std::shared_ptr<const MedialModel> slab = scene->evaluateAs<MedialModel>("slab");
    std::shared_ptr<const MedialModel> tube = scene->evaluateAs<MedialModel>("tube");
    std::shared_ptr<const Labels> ellipsoid = scene->evaluateAs<Labels>("ell.labels");
    std::shared_ptr<const Labels> arc = scene->evaluateAs<Labels>("arc.labels");
};

Fitted& fitted()
{
    static Fitted f;
    return f;
}
}  // namespace

TEST_CASE("nodes/shape.medial: a slab fitted to an ellipsoid matches its surface within a voxel")
{
    const FitQuality r = measureQuality(*fitted().slab, *fitted().ellipsoid, 1);
    MESSAGE("ellipsoid slab: " << r.text());
    CHECK(r.mean <= 1.0);
    CHECK(r.p95 <= 2.0);
}

TEST_CASE("nodes/shape.medial: a tube fitted to a curved tube follows its bend")
{
    const FitQuality r = measureQuality(*fitted().tube, *fitted().arc, 1);
    MESSAGE("curved tube: " << r.text());
    CHECK(r.mean <= 1.0);
    CHECK(r.p95 <= 2.0);
    // The middle of the 180-degree arc is straight above its centre of curvature (0, 0, -40).
    const glm::vec3 middle = fitted().tube->medial(0.5f, 0.0f);
    CHECK(std::abs(middle.x) < 3.0f);  // within about a voxel (3 x 3 x 2.5 mm)
    CHECK(std::abs(middle.z - 40.0f) < 3.0f);
}

TEST_CASE("nodes/shape.medial: u increases along the object, and the tube's ends are at u = 0 and 1")
{
    const MedialModel& tube = *fitted().tube;
    for (size_t i = 1; i < tube.rows.size(); ++i) CHECK(tube.rows[i].u > tube.rows[i - 1].u);
    const LabelField field(*fitted().arc, 1);
    // Every spoke of the end rows is the tip: a point of the label's surface on the round end
    // cap, one tube radius (15 mm) from the arc's end point (+-80, 0, -40).
    for (float u : {0.0f, 1.0f}) {
        const glm::vec3 a = tube.boundary(u, 0.1f), b = tube.boundary(u, 0.6f);
        CHECK(glm::length(a - b) < 0.01f);
        CHECK(std::abs(field.at(a) - 0.5f) < 0.25f);
        const glm::vec3 end(a.x > 0 ? 80.0f : -80.0f, 0.0f, -40.0f);
        CHECK(std::abs(glm::length(a - end) - 15.0f) < 3.0f);
        CHECK(a.z < -40.0f);  // beyond the arc's end, on the cap
    }
    // Along u the medial axis runs from one end of the arc (x < 0 or > 0) to the other.
    CHECK(tube.medial(0.1f, 0).x * tube.medial(0.9f, 0).x < 0);
}

TEST_CASE("nodes/shape.medial: a slab's two sides are the two halves of v, t = 0.5 lies inside")
{
    const MedialModel& slab = *fitted().slab;
    const glm::vec3 m = slab.medial(0.5f, 0.25f);
    const glm::vec3 top = slab.boundary(0.5f, 0.25f), bottom = slab.boundary(0.5f, 0.75f);
    CHECK((top.z - m.z) * (bottom.z - m.z) < 0);  // opposite sides of the sheet (z is the thin axis)
    CHECK(std::abs(top.z - m.z) == doctest::Approx(10).epsilon(0.1));
    const LabelField field(*fitted().ellipsoid, 1);
    const Mesh skin = slab.surface(0.5f, 2);
    size_t inside = 0;
    for (const auto& p : skin.positions) inside += field.at(p) > 0.4f;  // the ends' tips lie on the surface
    CHECK(inside > 0.97 * skin.positions.size());
    for (const auto& uvt : skin.uvt) CHECK(uvt.z == doctest::Approx(0.5));
}

TEST_CASE("nodes/shape.medial: the boundary surface's normals point outward")
{
    const Mesh boundary = fitted().slab->surface(1.0f, 2);
    double outward = 0;
    for (size_t i = 0; i < boundary.positions.size(); ++i) outward += glm::dot(boundary.normals[i], boundary.positions[i]);
    CHECK(outward > 0);  // the ellipsoid is centred at the origin
}

TEST_CASE("nodes/shape.medial: a Pablo .m3d quad figure, read and written")
{
    const auto file = std::filesystem::path(MGR_SOURCE_DIR) / "nodes" / "shape" / "fixtures" / "slab.m3d";
    const MedialModel m = readM3d(file);
    CHECK(m.rows.size() == 4);  // two rows of atoms and the two ends
    CHECK(m.spokesPerRow() == 8);
    CHECK(m.name == "plate");
    // Row 1 (atom row 0 at y = -5): the middle atom's top spoke reaches z = +5.
    CHECK(m.rows[1].spokes[2].tip.z == doctest::Approx(5));
    CHECK(m.rows[1].spokes[0].tip.x == doctest::Approx(-14));  // the crest of atom 0: the seam
    TempDir dir;
    writeM3d(m, dir / "again.m3d");
    const MedialModel again = readM3d(dir / "again.m3d");
    for (size_t i = 0; i < m.rows.size(); ++i)
        for (size_t k = 0; k < m.rows[i].spokes.size(); ++k)
            CHECK(glm::length(again.rows[i].spokes[k].tip - m.rows[i].spokes[k].tip) < 1e-3f);
}

TEST_CASE("nodes/shape.medial: errors name the field and the line")
{
    SceneError e = expectSceneError(
        "mgr: 1\nnodes:\n  ell: {type: image.phantom, kind: ellipsoid, size: [20, 20, 20]}\n"
        "  m:\n    type: shape.medial\n    fit: {labels: ell.labels, label: 7}\n");
    CHECK(e.field() == "fit.label");
    CHECK(e.message().find("too few") != std::string::npos);
    e = expectSceneError("mgr: 1\nnodes:\n  ell: {type: image.phantom, kind: ellipsoid, size: [20, 20, 20]}\n"
                         "  m: {type: shape.medial, fit: {labels: ell.labels, kind: tube, grid: [8, 3]}}\n");
    CHECK(e.message() == "a tube's grid is [n, 1]");
    TempDir dir;
    writeText(dir / "bad.m3d", "model {\n  figure[0] {\n    numRows = 2;\n");
    writeText(dir / "s.yaml", "mgr: 1\nnodes:\n  m: {type: shape.medial, file: bad.m3d}\n");
    e = expectSceneErrorInFile(dir / "s.yaml");
    CHECK(e.message().find("is never closed") != std::string::npos);
    // Found by fuzzing: a count beyond an int was cast (undefined) before it was checked.
    writeText(dir / "bad.m3d", "model {\n  figure[0] {\n    numRows = 2.5e112;\n    numColumns = 3;\n  }\n}\n");
    e = expectSceneErrorInFile(dir / "s.yaml");
    CHECK(e.message().find("quad figures of 1 x 2 to 10000 x 10000 atoms") != std::string::npos);
}

TEST_CASE("nodes/shape.medial: validate finds a bad grid, a tube needs no grid, fits are cached on disk")
{
    const std::string scene = "mgr: 1\nnodes:\n  ell: {type: image.phantom, kind: tube}\n"
                              "  m: {type: shape.medial, fit: {labels: ell.labels, kind: tube}}\n";
    TempDir dir;
    writeText(dir / "ok.yaml", scene);
    CHECK(runMgr("validate " + (dir / "ok.yaml").string()).code == 0);
    writeText(dir / "bad.yaml", "mgr: 1\nnodes:\n  ell: {type: image.phantom, kind: tube}\n"
                                "  m: {type: shape.medial, fit: {labels: ell.labels, kind: tube, grid: [8, 3]}}\n");
    const CommandResult bad = runMgr("validate " + (dir / "bad.yaml").string());
    CHECK(bad.code == 2);
    CHECK(bad.err.find("bad.yaml:4:") != std::string::npos);
    CHECK(bad.err.find("a tube's grid is [n, 1]") != std::string::npos);
    // Evaluated twice with one cache folder: the second reads the fit back.
    const std::string cache = " --cache " + (dir / "cache").string();
    const CommandResult first = runMgr("info " + (dir / "ok.yaml").string() + cache);
    const CommandResult second = runMgr("info " + (dir / "ok.yaml").string() + cache);
    CHECK(first.out.find("evaluated 2, from cache 0") != std::string::npos);
    CHECK(second.out.find("evaluated 0, from cache 2") != std::string::npos);
    CHECK(second.out.find("two-sided distance") != std::string::npos);  // the fit's quality is kept too
}

TEST_CASE("nodes/shape.medial: a fit worse than its tolerances is a warning naming the node")
{
    TempDir dir;
    // Three rows and four spokes cannot follow a bent tube.
    writeText(dir / "s.yaml", "mgr: 1\nnodes:\n  arc: {type: image.phantom, kind: tube}\n"
                              "  coarse: {type: shape.medial, fit: {labels: arc.labels, kind: tube, grid: [3, 1], spokes: 4}}\n");
    const CommandResult r = runMgr("info " + (dir / "s.yaml").string() + " --no-cache");
    CHECK(r.code == 0);
    CHECK(r.err.find("s.yaml:4:3: warning: node 'coarse': the fit's two-sided p95 distance") != std::string::npos);
    CHECK(r.err.find("Dice") != std::string::npos);
}

TEST_CASE("nodes/shape.medial: a fit's frame is signed by the world, so a rotated copy's (u, v) point the same ways")
{
    // The same ellipsoid slab turned 20 degrees about z: u runs toward +x (the long axis's
    // largest component) from the end at smaller x, and v = 0.25's side faces +z (the sheet's
    // normal signed by the world) in both fits.
    auto f = loadYaml("mgr: 1\nnodes:\n"
                      "  ell: {type: image.phantom, kind: ellipsoid, size: [80, 60, 40], spacing: [1, 1, 1], ellipsoid: {radii: [30, 20, 10], value: 1000}}\n"
                      "  turned: {type: image.phantom, kind: ellipsoid, size: [80, 60, 40], spacing: [1, 1, 1], ellipsoid: {radii: [30, 20, 10], value: 1000},"
                      " transform: {rotate: [0, 0, 20]}}\n"
                      "  a: {type: shape.medial, fit: {labels: ell.labels, kind: slab, grid: [10, 6]}}\n"
                      "  b: {type: shape.medial, fit: {labels: turned.labels, kind: slab, grid: [10, 6]}}\n");
    for (const char* id : {"a", "b"}) {
        CAPTURE(id);
        const auto m = f->evaluateAs<MedialModel>(id);
        CHECK(m->medial(0.95f, 0.25f).x > m->medial(0.05f, 0.25f).x + 30.0f);
        const glm::vec3 centre = m->medial(0.5f, 0.25f);
        CHECK(m->boundary(0.5f, 0.25f).z - centre.z > 5.0f);   // the top side: +z
        CHECK(m->boundary(0.5f, 0.75f).z - centre.z < -5.0f);  // the bottom: -z
    }
}

TEST_CASE("nodes/shape.medial: a fit like another model takes its grid and its ends, so their (u, v, t) correspond")
{
    // The curved tube and a copy warped by a known smooth field (4 mm waves): fitted like the
    // original, each (u, v, t) of the copy lies where the field takes the original's, to within
    // what the shapes allow; and a kind that differs from the model's is refused.
    const std::string scene = "mgr: 1\nnodes:\n"
                              "  arc: {type: image.phantom, kind: tube}\n"
                              "  wave: {type: image.field, wave: {over: arc.labels, amplitude: 4, wavelength: 70, spacing: 3}}\n"
                              "  bent: {type: image.warp, labels: arc.labels, field: wave}\n"
                              "  a: {type: shape.medial, fit: {labels: arc.labels, kind: tube, grid: [14, 1], spokes: 16}}\n"
                              "  b: {type: shape.medial, fit: {labels: bent.labels, kind: tube, like: a}}\n";
    auto f = loadYaml(scene + "  alone: {type: shape.medial, fit: {labels: bent.labels, kind: tube, grid: [14, 1], spokes: 16}}\n");
    const auto a = f->evaluateAs<MedialModel>("a"), b = f->evaluateAs<MedialModel>("b"), alone = f->evaluateAs<MedialModel>("alone");
    const auto field = f->evaluateAs<Field>("wave");
    CHECK(b->grid == a->grid);
    CHECK(b->spokesPerRow() == a->spokesPerRow());
    auto correspondence = [&](const MedialModel& m) {
        double error = 0;
        int n = 0;
        for (float u = 0.1f; u < 0.95f; u += 0.1f)
            for (float v = 0.0625f; v < 1.0f; v += 0.125f)
                for (float t : {0.0f, 0.5f, 1.0f}) {
                    const glm::dvec3 y(m.at(u, v, t));
                    const glm::dvec3 d(field->sampleLinear(y, 0), field->sampleLinear(y, 1), field->sampleLinear(y, 2));
                    error += glm::length(glm::dvec3(a->at(u, v, t)) - (y + d));
                    ++n;
                }
        return error / n;
    };
    const double like = correspondence(*b), single = correspondence(*alone);
    MESSAGE("mean correspondence error: fitted like " << like << " mm, alone " << single << " mm");
    CHECK(like < 4.0);  // the warp moves points by up to 6.9 mm, 4.4 on average
    CHECK(like <= single);
    const SceneError e = expectSceneError(scene + "  c:\n    type: shape.medial\n    fit: {labels: bent.labels, kind: slab, like: a}\n");
    CHECK(e.nodeId() == "c");
    CHECK(std::string(e.what()).find("is a tube, this fit a slab") != std::string::npos);
}

namespace {
// A mesh as BYU with its -uvt and -mpos sidecars (the seed's layout; triangles only).
void writeByuWithSidecars(const Mesh& m, const std::filesystem::path& file)
{
    auto write = [&](const std::filesystem::path& path, const std::vector<glm::vec3>& points) {
        std::ofstream out(path);
        out << "1 " << points.size() << " " << m.triangles.size() << " " << 3 * m.triangles.size() << "\n1 " << m.triangles.size() << "\n";
        out.precision(9);
        for (const glm::vec3& p : points) out << p.x << " " << p.y << " " << p.z << "\n";
        for (const glm::uvec3& t : m.triangles) out << t.x + 1 << " " << t.y + 1 << " -" << t.z + 1 << "\n";
    };
    write(file, m.positions);
    write(file.parent_path() / (file.stem().string() + "-uvt.byu"), m.uvt);
    write(file.parent_path() / (file.stem().string() + "-mpos.byu"), m.medial);
}
}  // namespace

TEST_CASE("nodes/shape.medial: a model from a BYU mesh with (u, v, t) and medial sidecars, catalogued as a fit is")
{
    // The fitted ellipsoid slab's surface, written as the seed's BYU with sidecars, read back by
    // shape.mesh and resampled: the same model within a fraction of a voxel, and a catalog of it
    // covers the label as the fit's catalog does.
    TempDir dir;
    writeByuWithSidecars(*fitted().scene->evaluateAs<Mesh>("slab.surface"), dir / "slab.byu");
    auto f = loadYaml(kPhantoms + "  byu: {type: shape.mesh, file: " + (dir / "slab.byu").string() + "}\n"
                      "  from_byu: {type: shape.medial, mesh: {surface: byu, kind: slab, rows: 37, spokes: 64}}\n"
                      "  cat: {type: catalog.scene, shapes: [from_byu], reference: ell.labels}\n");
    const auto model = f->evaluateAs<MedialModel>("from_byu");
    const MedialModel& fit = *fitted().slab;
    double sum = 0, most = 0;
    int n = 0;
    for (float u = 0.05f; u < 0.96f; u += 0.05f)
        for (float v = 0.02f; v < 1.0f; v += 0.04f)
            for (float t : {0.0f, 0.5f, 1.0f}) {
                const double d = glm::length(model->at(u, v, t) - fit.at(u, v, t));
                sum += d, most = std::max(most, d), ++n;
            }
    MESSAGE("resampled from BYU: mean " << sum / n << " mm, max " << most << " mm from the fit");
    CHECK(sum / n < 0.3);
    CHECK(most < 1.5);
    const auto catalog = f->evaluateAs<Catalog>("cat");
    const auto labels = fitted().ellipsoid;
    int inside = 0, found = 0;
    const Geometry& g = labels->geometry;
    for (int k = 0; k < g.size.z; k += 2)
        for (int j = 0; j < g.size.y; j += 2)
            for (int i = 0; i < g.size.x; i += 2) {
                const glm::dvec3 x = g.indexToWorld({i, j, k});
                if (labels->sampleNearest(x) != 1) continue;
                ++inside;
                const Catalog::Sample s = catalog->at(x);
                found += s.object == 1 && s.t <= 1.0f;
            }
    CAPTURE(inside);
    CHECK(found >= 0.93 * inside);
    // A mesh without (u, v, t) cannot be one: named at the mesh, with the node and its line.
    const SceneError e = expectSceneError(kPhantoms + "  plain: {type: shape.mesh, file: " + (std::filesystem::path(MGR_SOURCE_DIR) / "nodes" / "shape" / "fixtures" / "cube.byu").string() + "}\n"
                                          "  m:\n    type: shape.medial\n    mesh: {surface: plain}\n");
    CHECK(e.nodeId() == "m");
    CHECK(std::string(e.what()).find("carries no (u, v, t)") != std::string::npos);
}
