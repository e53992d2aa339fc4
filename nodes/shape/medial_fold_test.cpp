// Object coordinates that hold: fits that do not fold on curved and bent shapes in any pose,
// and the measures that would see it if they did (fit_quality.h).
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <numbers>
#include <optional>

#include "nodes/shape/fit_quality.h"
#include "nodes/shape/medial_fit.h"
#include "runtime/io/volume_io.h"
#include "tests/support/harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {

// A label volume of 1 mm voxels centred on the origin where `inside(world)` holds.
Labels shapeLabels(glm::ivec3 size, const std::function<bool(const glm::dvec3&)>& inside)
{
    Geometry g;
    g.size = size;
    g.origin = -0.5 * glm::dvec3(size - 1);
    Labels l;
    static_cast<Volume&>(l) = makeVolume(g, ScalarType::U8, [&](int i, int j, int k) { return inside(g.indexToWorld({i, j, k})) ? 1 : 0; });
    return l;
}

FitQuality fitAndMeasure(const Labels& labels, MedialKind kind, FitRequest request = {})
{
    request.kind = kind;
    const MedialModel model = fitMedial(LabelField(labels, 1), request);
    return measureQuality(model, labels, 1);
}

// The targets: Dice >= 0.92, round trip >= 99 %, two-sided p95 <= 1.5 voxels, and no fold
// (the boundary's share allows for a winding-number probe's sampling: one face in 600).
void checkGood(const FitQuality& q, MedialKind)
{
    CHECK(q.mapFolds == 0.0);
    CHECK(q.folded <= 0.002);
    CHECK(q.dice >= 0.92);
    CHECK(q.roundTrip >= 0.99);
    CHECK(q.p95 <= 1.5);
}

// A 30 x 20 x 10 mm ellipsoid turned `degrees` about z.
Labels ellipsoid(double degrees)
{
    const double a = degrees * std::numbers::pi / 180.0, c = std::cos(a), s = std::sin(a);
    return shapeLabels({72, 72, 28}, [=](const glm::dvec3& p) {
        const glm::dvec3 q{c * p.x + s * p.y, -s * p.x + c * p.y, p.z};
        return glm::dot(q / glm::dvec3(30, 20, 10), q / glm::dvec3(30, 20, 10)) <= 1.0;
    });
}

// A tube of radius `r` around the arc of radius R through `degrees`, in the x-y plane.
Labels bentTube(double R, double r, double degrees)
{
    const double half = 0.5 * degrees * std::numbers::pi / 180.0;
    return shapeLabels({96, 96, 2 * static_cast<int>(r) + 8}, [=](const glm::dvec3& p) {
        const glm::dvec3 q = p + glm::dvec3(0, R * std::cos(half) * 0.5, 0);  // keep the bend in the grid
        const double angle = std::atan2(q.x, q.y);
        if (std::abs(angle) > half) return false;
        return std::hypot(std::hypot(q.x, q.y) - R, q.z) <= r;
    });
}

}  // namespace

namespace {

// A straight tube along x: rows at x = -10 .. 10, rings of radius 3; folded, its middle row is
// put back behind the row before it.
MedialModel straightTube(bool folded)
{
    MedialModel m;
    m.kind = MedialKind::Tube;
    m.grid = {7, 1};
    for (int i = 0; i < 7; ++i) {
        MedialRow row;
        row.u = static_cast<float>(i) / 6.0f;
        const float x = -10.0f + 20.0f * row.u - (folded && i == 3 ? 6.0f : 0.0f);
        const float r = i == 0 || i == 6 ? 0.0f : 3.0f;
        for (int k = 0; k < 12; ++k) {
            const float a = 2.0f * std::numbers::pi_v<float> * static_cast<float>(k) / 12.0f;
            row.spokes.push_back({{x, 0, 0}, {x, r * std::cos(a), r * std::sin(a)}});
        }
        m.rows.push_back(row);
    }
    return m;
}

}  // namespace

TEST_CASE("nodes/shape.medial: a folded map and a folded boundary are detected, a good one is not")
{
    const auto tube = straightTube;
    CHECK(mapFoldShare(tube(false), 2) == 0.0);
    CHECK(foldedShare(tube(false).surface(1.0f, 2), 0.3f) == doctest::Approx(0.0));
    CHECK(mapFoldShare(tube(true), 2) > 0.05);
    CHECK(foldedShare(tube(true).surface(1.0f, 2), 0.3f) > 0.05);
    // The winding number itself: 1 inside a closed surface, 0 outside.
    const Mesh s = tube(false).surface(1.0f, 4);
    CHECK(windingNumber(s, {0, 0, 0}) == doctest::Approx(1.0).epsilon(0.01));
    CHECK(windingNumber(s, {0, 0, 5}) == doctest::Approx(0.0).epsilon(0.01));
}

namespace {

// A closed box of half-sizes `h` at `c`, faces outward, every vertex's medial point its centre.
void addBox(Mesh& m, const glm::vec3& c, const glm::vec3& h)
{
    const auto base = static_cast<unsigned>(m.positions.size());
    for (int i = 0; i < 8; ++i) {
        m.positions.push_back(c + h * glm::vec3(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1));
        m.medial.push_back(c);
    }
    const unsigned quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
        m.triangles.push_back(glm::uvec3(q[0], q[1], q[2]) + base);
        m.triangles.push_back(glm::uvec3(q[0], q[2], q[3]) + base);
    }
}

size_t countOf(const std::vector<std::uint8_t>& flags)
{
    size_t n = 0;
    for (auto f : flags) n += f;
    return n;
}

}  // namespace

TEST_CASE("nodes/shape.medial: the winding query counts what the solid angles sum to, on closed surfaces folded or not")
{
    // Points on a lattice through and around each surface, none on it: the ray count and the
    // solid angles agree at every one (winding 2 where two closed surfaces overlap).
    auto agree = [](const Mesh& m, int expectLargest) {
        const WindingQuery query(m);
        CHECK(query.closed());
        int points = 0, largest = 0;
        for (double x = -12.31; x <= 12.3; x += 0.7)
            for (double y = -4.13; y <= 4.1; y += 0.55)
                for (double z = -4.07; z <= 4.1; z += 0.55) {
                    const glm::dvec3 p(x, y, z);
                    const double exact = windingNumber(m, p);
                    if (std::abs(exact - std::round(exact)) > 0.05) continue;  // near the surface
                    const double px = p.x, py = p.y, pz = p.z;
                    CAPTURE(px);
                    CAPTURE(py);
                    CAPTURE(pz);
                    CHECK(query.at(p) == doctest::Approx(exact).epsilon(1e-6).scale(1.0));
                    largest = std::max(largest, static_cast<int>(std::lround(std::abs(exact))));
                    ++points;
                }
        CHECK(points > 3000);
        CHECK(largest == expectLargest);
    };
    agree(straightTube(false).surface(1.0f, 4), 1);
    agree(straightTube(true).surface(1.0f, 4), 1);
    Mesh crossing;  // two boxes passing through each other: 2 where they overlap
    addBox(crossing, {-1.5f, 0, 0}, {2, 2, 2});
    addBox(crossing, {1.5f, 0.5f, 0.5f}, {2, 2, 2});
    agree(crossing, 2);
    // An open surface (the tube without its last ring of faces) has no whole winding numbers:
    // the query sums solid angles as windingNumber does.
    Mesh open = straightTube(false).surface(1.0f, 4);
    open.triangles.resize(open.triangles.size() - 2 * 48);
    const WindingQuery query(open);
    CHECK_FALSE(query.closed());
    for (const glm::dvec3 p : {glm::dvec3(9.5, 0, 0), glm::dvec3(0, 0, 0), glm::dvec3(0, 0, 5)})
        CHECK(query.at(p) == doctest::Approx(windingNumber(open, p)).epsilon(1e-9));
    const double atOpening = windingNumber(open, {9.5, 0, 0});  // about 0.31
    CHECK(atOpening > 0.1);
    CHECK(atOpening < 0.9);
}


TEST_CASE("nodes/shape.medial: boundary faces that cross or turn over are folds, surfaces nearly touching are not")
{
    // Two boxes 0.1 mm apart: no fold, though a probe 0.3 mm out of a facing side lands in the other box.
    Mesh apart;
    addBox(apart, {-2.05f, 0, 0}, {2, 2, 2});
    addBox(apart, {2.05f, 0, 0}, {2, 2, 2});
    CHECK(countOf(surfaceDefects(apart)) == 0);
    CHECK(foldedShare(apart, 0.05f) == 0.0);
    CHECK(foldedShare(apart, 0.3f) > 0.0);
    // Two boxes passing through each other: the faces that cross are found, and only those.
    Mesh crossing;
    addBox(crossing, {-1.5f, 0, 0}, {2, 2, 2});
    addBox(crossing, {1.5f, 0.5f, 0.5f}, {2, 2, 2});
    const std::vector<std::uint8_t> crossed = surfaceDefects(crossing);
    CHECK(countOf(crossed) > 0);
    CHECK(crossed[8] + crossed[9] == 0);  // the first box's far side, x = -3.5 (triangles 8 and 9)
    CHECK(crossed[10] + crossed[11] == 2);  // its side at x = 0.5, inside the second box
    CHECK(foldedShare(crossing, 0.05f) > 0.1);
    // One box with a face turned toward its centre.
    Mesh turned;
    addBox(turned, {0, 0, 0}, {2, 2, 2});
    std::swap(turned.triangles[4].y, turned.triangles[4].z);
    const std::vector<std::uint8_t> over = surfaceDefects(turned);
    CHECK(over[4] == 1);
    CHECK(countOf(over) == 1);
}

TEST_CASE("nodes/shape.medial: the fit does not depend on the object's pose")
{
    const FitQuality straight = fitAndMeasure(ellipsoid(0), MedialKind::Slab);
    const FitQuality turned = fitAndMeasure(ellipsoid(23), MedialKind::Slab);
    MESSAGE("axis-aligned: " << straight.text());
    MESSAGE("turned 23 degrees: " << turned.text());
    checkGood(straight, MedialKind::Slab);
    checkGood(turned, MedialKind::Slab);
    CHECK(std::abs(straight.p95 - turned.p95) < 0.5);
    CHECK(std::abs(straight.dice - turned.dice) < 0.02);
}

TEST_CASE("nodes/shape.medial: fold-free on a tube bent through 137 degrees, a banana and a bent slab")
{
    const FitQuality bent = fitAndMeasure(bentTube(24, 6, 137), MedialKind::Tube);
    MESSAGE("bent tube: " << bent.text());
    checkGood(bent, MedialKind::Tube);
    // A banana: thick in the middle, thin at the ends, along a 120-degree arc.
    const Labels banana = shapeLabels({96, 80, 36}, [](const glm::dvec3& p) {
        const glm::dvec3 q = p + glm::dvec3(0, 14, 0);
        const double angle = std::atan2(q.x, q.y), span = std::numbers::pi / 3.0;
        if (std::abs(angle) > span) return false;
        const double r = 2.0 + 9.0 * std::cos(0.5 * std::numbers::pi * angle / span);
        return std::hypot(std::hypot(q.x, q.y) - 30.0, q.z) <= r;
    });
    const FitQuality b = fitAndMeasure(banana, MedialKind::Tube);
    MESSAGE("banana: " << b.text());
    checkGood(b, MedialKind::Tube);
    // A slab 40 mm wide, 6 mm thick, bent round half a cylinder of radius 20 mm (a corpus callosum's arch).
    const Labels arch = shapeLabels({64, 52, 40}, [](const glm::dvec3& p) {
        const glm::dvec3 q = p + glm::dvec3(0, 0, 8);
        return q.z >= 0 && std::abs(std::hypot(q.x, q.z) - 20.0) <= 3.0 && std::abs(q.y) <= 20.0;
    });
    const FitQuality a = fitAndMeasure(arch, MedialKind::Slab);
    MESSAGE("bent slab: " << a.text());
    checkGood(a, MedialKind::Slab);
}

TEST_CASE("nodes/shape.medial: the locus measure: a straight tube turns 0, a quarter circle 90 degrees, a zigzag far more")
{
    // A tube whose row centres lie at `centre(i)`, rings of radius 2 square to x.
    auto model = [](int rows, const std::function<glm::vec3(int)>& centre) {
        MedialModel m;
        m.kind = MedialKind::Tube;
        m.grid = {rows, 1};
        for (int i = 0; i < rows; ++i) {
            MedialRow row;
            row.u = static_cast<float>(i) / static_cast<float>(rows - 1);
            for (int k = 0; k < 8; ++k) {
                const float a = 2.0f * std::numbers::pi_v<float> * static_cast<float>(k) / 8.0f;
                row.spokes.push_back({centre(i), centre(i) + glm::vec3(0, 2 * std::cos(a), 2 * std::sin(a))});
            }
            m.rows.push_back(row);
        }
        return m;
    };
    const CurveMeasure straight = medialCurves(model(11, [](int i) { return glm::vec3(2.0f * i, 0, 0); }));
    CHECK(straight.length == doctest::Approx(20.0));
    CHECK(straight.turning == doctest::Approx(0.0));
    const CurveMeasure arc = medialCurves(model(31, [](int i) {
        const float a = 0.5f * std::numbers::pi_v<float> * static_cast<float>(i) / 30.0f;
        return glm::vec3(20.0f * std::sin(a), 20.0f * (1.0f - std::cos(a)), 0);
    }));
    CHECK(arc.length == doctest::Approx(10.0 * std::numbers::pi).epsilon(0.01));
    CHECK(arc.turning == doctest::Approx(90.0).epsilon(0.04));
    const CurveMeasure zigzag = medialCurves(model(11, [](int i) { return glm::vec3(2.0f * i, i % 2 ? 1.0f : -1.0f, 0); }));
    CHECK(zigzag.turning > 600.0);  // 9 turns of 2 atan(1) = 90 degrees each
}

TEST_CASE("nodes/shape.medial: the medial locus is smooth: its length and turning hold whatever the rows")
{
    // A tube bent through 137 degrees round 24 mm: its centre line runs 57 mm along the bend,
    // plus the ends cast to the caps. Before the locus was smoothed along u, rows every 1 mm
    // read its voxels' wobble as turns of 15 degrees a row.
    const Labels tube = bentTube(24, 6, 137);
    std::vector<CurveMeasure> tubes;
    for (const int rows : {10, 20, 40}) {
        tubes.push_back(medialCurves(fitMedial(LabelField(tube, 1), FitRequest{MedialKind::Tube, rows, 1, 16})));
        MESSAGE("bent tube, " << rows << " rows: " << tubes.back().length << " mm, turning " << tubes.back().turning << " degrees");
    }
    for (const CurveMeasure& c : tubes) {
        CHECK(c.length == doctest::Approx(tubes.front().length).epsilon(0.03));
        CHECK(c.turning >= 100.0);  // it does bend
        CHECK(c.turning <= 1.6 * 137.0);
    }
    // Slabs: each atom's curve along u. The ellipsoid's are straight but for the ends, the
    // arch's turn 180 degrees round it. Unsmoothed, the ellipsoid's turned 761 degrees at 30
    // rows and 4107 at 60, and ran 75 then 109 mm; the arch's 581 and 1498 degrees.
    const Labels arch = shapeLabels({64, 52, 40}, [](const glm::dvec3& p) {
        const glm::dvec3 q = p + glm::dvec3(0, 0, 8);
        return q.z >= 0 && std::abs(std::hypot(q.x, q.z) - 20.0) <= 3.0 && std::abs(q.y) <= 20.0;
    });
    for (const auto& [name, labels, bound] : {std::tuple{std::string("ellipsoid"), ellipsoid(23), 420.0}, std::tuple{std::string("arch"), arch, 500.0}}) {
        const MedialModel fit = fitMedial(LabelField(labels, 1), FitRequest{MedialKind::Slab, 0, 0, 0});
        const CurveMeasure c = medialCurves(fit);
        const CurveMeasure fine = medialCurves(fitMedial(LabelField(labels, 1), FitRequest{MedialKind::Slab, 2 * fit.grid.x, fit.grid.y, 0}));
        MESSAGE(name << ", " << fit.grid.x << " rows: " << c.length << " mm, turning " << c.turning << " degrees; "
                     << 2 * fit.grid.x << " rows: " << fine.length << " mm, " << fine.turning << " degrees");
        CHECK(fine.length == doctest::Approx(c.length).epsilon(0.1));
        CHECK(c.turning <= bound);
        CHECK(fine.turning <= 1.25 * c.turning);
    }
}

TEST_CASE("nodes/shape.medial: the grid follows the kind and the object's size")
{
    const Labels labels = bentTube(24, 6, 137);
    const MedialModel tube = fitMedial(LabelField(labels, 1), FitRequest{MedialKind::Tube, 0, 0, 0});
    CHECK(tube.grid.y == 1);
    CHECK(tube.grid.x >= 8);
    CHECK(tube.spokesPerRow() >= 12);
    const MedialModel asked = fitMedial(LabelField(labels, 1), FitRequest{MedialKind::Tube, 9, 1, 14});
    CHECK(asked.grid.x == 9);
    CHECK(asked.spokesPerRow() == 14);
}

namespace {

// AAL from the sample data (tools/fetch-data.sh); none, with a message, where it is not there.
std::optional<Labels> aalAtlas()
{
    if (!haveSampleData()) {
        MESSAGE("skipped: run tools/fetch-data.sh");
        return std::nullopt;
    }
    Labels aal;
    static_cast<Volume&>(aal) = readVolume(std::filesystem::path(MGR_DATA_DIR) / "mricron" / "aal.nii.gz");
    return aal;
}

}  // namespace

TEST_CASE("nodes/shape.medial: an atlas slab's locus holds its turning with twice the rows")
{
    // AAL's right parahippocampal gyrus (40) and right thalamus (78): with sections in their
    // planes only, their atoms turned 2 754 and 2 281 degrees at twice the rows, against 365
    // and 196 at the default grid; the planes of neighbouring rows met inside the sheet and the
    // band between them cut the sections short, row by row. Level-set sections keep them.
    const std::optional<Labels> atlas = aalAtlas();
    if (!atlas) return;
    const Labels& aal = *atlas;
    for (const int label : {40, 78}) {
        CAPTURE(label);
        const MedialModel fit = fitMedial(LabelField(aal, label), FitRequest{MedialKind::Slab, 0, 0, 0});
        const CurveMeasure c = medialCurves(fit);
        const CurveMeasure fine = medialCurves(fitMedial(LabelField(aal, label), FitRequest{MedialKind::Slab, 2 * fit.grid.x, fit.grid.y, 0}));
        MESSAGE(fit.grid.x << " rows: turning " << c.turning << " degrees; " << 2 * fit.grid.x << " rows: " << fine.turning);
        CHECK(fine.turning <= 2.0 * c.turning);
        CHECK(foldedShare(fit.surface(1.0f, 2), 0.05f) <= 1e-5);  // a face of no area reads as 1e-7
        CHECK(mapFoldShare(fit, 2) == 0.0);
    }
}

TEST_CASE("nodes/shape.medial: a sized fit that folds a little is fitted again at a grid near it, a grid asked for is kept")
{
    // AAL's left hippocampus (37): at the grid its size gives, 29 rows of 32 spokes, one cell
    // near its head stays folded whatever the repair does (0.006 % of the boundary, 0.03 % of
    // the map); a row or two more or fewer, it does not.
    const std::optional<Labels> atlas = aalAtlas();
    if (!atlas) return;
    const Labels& aal = *atlas;
    const LabelField field(aal, 37);
    const MedialModel sized = fitMedial(field, FitRequest{MedialKind::Tube, 0, 0, 0});
    CHECK(foldedShare(sized.surface(1.0f, 2), 0.05f) <= 1e-5);
    CHECK(mapFoldShare(sized, 2) == 0.0);
    CHECK(sized.note.find("sized from the object folded") != std::string::npos);
    const MedialModel asked = fitMedial(field, FitRequest{MedialKind::Tube, 29, 1, 32});
    CHECK(asked.grid.x == 29);
    CHECK(asked.spokesPerRow() == 32);
    CHECK(mapFoldShare(asked, 2) + foldedShare(asked.surface(1.0f, 2), 0.05f) > 1e-5);
    CHECK(asked.note.find("sized from the object") == std::string::npos);
}
