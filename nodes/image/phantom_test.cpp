#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "runtime/model/volume.h"
#include "tests/support/harness.h"

using namespace mgr;

namespace {

// Small grids keep these fast; 2 mm voxels resolve the default shapes well.
const char* kEllipsoidScene = R"(mgr: 1
nodes:
  p: {type: image.phantom, kind: ellipsoid, size: [80, 64, 56], spacing: [2, 2, 2],
      ellipsoid: {center: [4, -6, 3], radii: [40, 30, 25], value: 60, label: 7}}
)";

const char* kPelvisScene = R"(mgr: 1
nodes:
  p: {type: image.phantom, kind: pelvis}
)";

glm::dvec3 worldOf(const Volume& v, std::size_t voxel)
{
    const auto& s = v.geometry.size;
    const auto n = static_cast<std::size_t>(s.x) * static_cast<std::size_t>(s.y);
    return v.geometry.indexToWorld({static_cast<double>(voxel % static_cast<std::size_t>(s.x)),
                                    static_cast<double>(voxel / static_cast<std::size_t>(s.x) % static_cast<std::size_t>(s.y)),
                                    static_cast<double>(voxel / n)});
}

struct LabelStats {
    std::size_t count = 0;
    glm::dvec3 centroid{0.0};  // world mm
};

LabelStats statsOf(const Labels& labels, int value)
{
    LabelStats s;
    for (std::size_t v = 0; v < labels.voxelCount(); ++v) {
        if (static_cast<int>(labels.at(v)) != value) continue;
        ++s.count;
        s.centroid += worldOf(labels, v);
    }
    if (s.count) s.centroid /= static_cast<double>(s.count);
    return s;
}

std::size_t argmax(const Volume& v)
{
    std::size_t best = 0;
    for (std::size_t i = 1; i < v.voxelCount(); ++i)
        if (v.at(i) > v.at(best)) best = i;
    return best;
}

glm::dvec3 displacementAt(const Volume& field, const glm::dvec3& world)
{
    return {field.sampleLinear(world, 0), field.sampleLinear(world, 1), field.sampleLinear(world, 2)};
}

bool sameBytes(const PortValuePtr& a, const PortValuePtr& b)
{
    const auto* va = dynamic_cast<const Volume*>(a.get());
    const auto* vb = dynamic_cast<const Volume*>(b.get());
    return va && vb && va->geometry.sameGrid(vb->geometry, 0.0) && va->data == vb->data;
}

}  // namespace

TEST_CASE("nodes/image.phantom: ellipsoid voxel count matches its volume")
{
    auto f = test::loadYaml(kEllipsoidScene);
    auto labels = f->evaluateAs<Labels>("p.labels");
    const double expected = 4.0 / 3.0 * std::numbers::pi * 40 * 30 * 25 / (2.0 * 2.0 * 2.0);
    const auto inside = static_cast<double>(statsOf(*labels, 7).count);
    CHECK(inside == doctest::Approx(expected).epsilon(0.02));
    CHECK(statsOf(*labels, 7).centroid.x == doctest::Approx(4).epsilon(0.01));
    REQUIRE(labels->table.find(7) != nullptr);
    CHECK(labels->table.find(7)->name == "ellipsoid");
    CHECK(labels->table.colorOf(7).a == doctest::Approx(1.0f));
}

TEST_CASE("nodes/image.phantom: ellipsoid inside has its value, outside is air, the edge is blended")
{
    auto f = test::loadYaml(kEllipsoidScene);
    auto ct = f->evaluateAs<Volume>("p");  // a bare reference means the intensity
    auto labels = f->evaluateAs<Labels>("p.labels");
    CHECK(ct->scalar == ScalarType::I16);
    CHECK(ct->units == "HU");
    REQUIRE(ct->window.has_value());
    CHECK(ct->sampleNearest({4, -6, 3}) == 60);
    CHECK(labels->sampleNearest({4, -6, 3}) == 7);
    CHECK(ct->sampleNearest({4, -6, 3 + 27}) == -1000);  // 2 mm beyond the top
    CHECK(labels->sampleNearest({4, -6, 3 + 27}) == 0);
    // Partial volume: somewhere on the surface a voxel lies strictly between air and the value.
    bool blended = false;
    for (std::size_t v = 0; v < ct->voxelCount() && !blended; ++v) blended = ct->at(v) > -900 && ct->at(v) < 0;
    CHECK(blended);
    CHECK(ct->range[0].min == -1000);
    CHECK(ct->range[0].max == 60);
}

TEST_CASE("nodes/image.phantom: a tube follows its arc and leaves the centre of curvature empty")
{
    auto f = test::loadYaml(R"(mgr: 1
nodes:
  p: {type: image.phantom, kind: tube, size: [100, 30, 64], spacing: [2, 2, 2],
      tube: {center: [0, 0, -40], radius: 10, bend_radius: 60, angle: 180, value: 300}}
)");
    auto labels = f->evaluateAs<Labels>("p.labels");
    auto ct = f->evaluateAs<Volume>("p.intensity");
    CHECK(labels->sampleNearest({0, 0, 20}) == 1);    // the arc's middle, above the centre
    CHECK(labels->sampleNearest({-60, 0, -40}) == 1);  // one end
    CHECK(labels->sampleNearest({60, 0, -40}) == 1);   // the other
    CHECK(labels->sampleNearest({0, 0, -40}) == 0);    // the centre of curvature
    CHECK(labels->sampleNearest({0, 0, 20 + 14}) == 0);
    CHECK(ct->sampleNearest({0, 0, 20}) == 300);
    // A half torus plus the two half-ball ends (one ball in all).
    const double expected = (std::numbers::pi * 10 * 10 * 60 * std::numbers::pi + 4.0 / 3.0 * std::numbers::pi * 1000) / 8.0;
    CHECK(static_cast<double>(statsOf(*labels, 1).count) == doctest::Approx(expected).epsilon(0.03));
    REQUIRE(labels->table.find(1) != nullptr);
    CHECK(labels->table.find(1)->name == "tube");
}

TEST_CASE("nodes/image.phantom: a tube wider than its bend is reported at tube.radius")
{
    const SceneError e = test::expectSceneError(R"(mgr: 1
nodes:
  p:
    type: image.phantom
    kind: tube
    tube:
      radius: 50
      bend_radius: 40
)");
    CHECK(e.nodeId() == "p");
    CHECK(e.field() == "tube.radius");
    CHECK(e.line() == 7);
}

TEST_CASE("nodes/image.phantom: pelvis has all five organs where anatomy puts them")
{
    auto f = test::loadYaml(kPelvisScene);
    auto labels = f->evaluateAs<Labels>("p.labels");
    const char* names[] = {"body", "bone", "bladder", "prostate", "rectum"};
    for (int value = 1; value <= 5; ++value) {
        CAPTURE(value);
        REQUIRE(labels->table.find(value) != nullptr);
        CHECK(labels->table.find(value)->name == names[value - 1]);
        CHECK(statsOf(*labels, value).count > 100);
    }
    const LabelStats bladder = statsOf(*labels, 3), prostate = statsOf(*labels, 4), rectum = statsOf(*labels, 5);
    // LPS: -y is anterior, +z superior.
    CHECK(bladder.centroid.z > prostate.centroid.z + 20);
    CHECK(bladder.centroid.y < prostate.centroid.y - 5);
    CHECK(rectum.centroid.y > prostate.centroid.y + 20);
    CHECK(std::abs(prostate.centroid.x) < 1.0);
    // A full bladder holds about 470 ml, a half-full one about 200 ml (1 ml = 1000 mm^3).
    const double ml = static_cast<double>(bladder.count) * 3 * 3 * 2.5 / 1000.0;
    CHECK(ml == doctest::Approx(202).epsilon(0.05));
    // Distinct colors.
    for (int a = 1; a <= 5; ++a)
        for (int b = a + 1; b <= 5; ++b) CHECK(labels->table.colorOf(a) != labels->table.colorOf(b));
}

TEST_CASE("nodes/image.phantom: pelvis bone is left-right symmetric")
{
    auto f = test::loadYaml(kPelvisScene);
    auto labels = f->evaluateAs<Labels>("p.labels");
    const glm::ivec3 n = labels->geometry.size;  // the grid is centred on x = 0
    std::size_t bone = 0, mismatched = 0, left = 0;
    for (int k = 0; k < n.z; ++k)
        for (int j = 0; j < n.y; ++j)
            for (int i = 0; i < n.x; ++i) {
                const bool here = labels->at(labels->index(i, j, k)) == 2;
                const bool mirror = labels->at(labels->index(n.x - 1 - i, j, k)) == 2;
                bone += here;
                left += here && i >= n.x / 2;
                mismatched += here != mirror;
            }
    REQUIRE(bone > 1000);
    CHECK(static_cast<double>(mismatched) < 0.002 * static_cast<double>(bone));
    CHECK(static_cast<double>(left) == doctest::Approx(static_cast<double>(bone) / 2).epsilon(0.01));
}

TEST_CASE("nodes/image.phantom: pelvis intensities are CT-like")
{
    auto f = test::loadYaml(kPelvisScene);
    auto ct = f->evaluateAs<Volume>("p");
    auto labels = f->evaluateAs<Labels>("p.labels");
    CHECK(ct->sampleNearest({0, -140, 0}) == -1000);  // in front of the body
    CHECK(ct->sampleNearest({180, 0, 0}) == -1000);
    CHECK(ct->sampleNearest({0, -43, -48}) == doctest::Approx(45).epsilon(0.01));     // prostate centre
    CHECK(ct->sampleNearest({0, -56, 0}) == doctest::Approx(10).epsilon(0.01));       // urine
    CHECK(ct->sampleNearest({92, -15, -35}) == doctest::Approx(300).epsilon(0.01));   // femoral head, cancellous
    CHECK(ct->sampleNearest({-160, 0, 0}) == doctest::Approx(-100).epsilon(0.01));    // subcutaneous fat
    CHECK(ct->range[0].max > 1000);  // cortical bone
    // Some rectum voxels hold gas.
    bool gas = false;
    for (std::size_t v = 0; v < ct->voxelCount() && !gas; ++v) gas = labels->at(v) == 5 && ct->at(v) < -900;
    CHECK(gas);
}

TEST_CASE("nodes/image.phantom: the dose grid is its own and peaks at the target")
{
    auto f = test::loadYaml(kPelvisScene);
    auto ct = f->evaluateAs<Volume>("p");
    auto dose = f->evaluateAs<Volume>("p.dose");
    CHECK(dose->units == "Gy");
    CHECK(dose->scalar == ScalarType::F32);
    CHECK(glm::length(dose->geometry.spacing - ct->geometry.spacing) > 0.5);
    CHECK(glm::length(dose->geometry.origin - ct->geometry.origin) > 10);
    CHECK(dose->voxelCount() < ct->voxelCount() / 10);
    const glm::dvec3 prostate{0, -43, -48};
    CHECK(dose->range[0].max == doctest::Approx(78).epsilon(0.005));
    CHECK(glm::length(worldOf(*dose, argmax(*dose)) - prostate) < 8.0);
    CHECK(dose->sampleLinear(prostate) == doctest::Approx(78).epsilon(0.01));
    // The planning target's edge (17 mm prostate half-height + 7 mm margin) gets half the dose;
    // 40 mm out only the bath is left.
    CHECK(dose->sampleLinear(prostate + glm::dvec3(0, 0, 17 + 7)) == doctest::Approx(39.4).epsilon(0.05));
    CHECK(dose->sampleLinear(prostate + glm::dvec3(0, -16 - 40, 0)) < 0.1 * 78);
    // By world position the dose sub-box lies inside the CT.
    const glm::dvec3 far = dose->geometry.indexToWorld(glm::dvec3(dose->geometry.size - 1));
    CHECK(ct->containsIndex(ct->geometry.worldToIndex(dose->geometry.origin)));
    CHECK(ct->containsIndex(ct->geometry.worldToIndex(far)));
}

TEST_CASE("nodes/image.phantom: bladder filling moves the wall outward and nothing far away")
{
    auto f = test::loadYaml(kPelvisScene);  // bladder_fill 0.5 -> fill_to 1
    auto field = f->evaluateAs<Volume>("p.displacement");
    auto ct = f->evaluateAs<Volume>("p");
    CHECK(field->components == 3);
    CHECK(field->units == "mm");
    CHECK_FALSE(field->geometry.sameGrid(ct->geometry));
    // Half full: radii (42.5, 35, 32.5) about (0, -56.0, 0.18); full: (55, 45, 45) about
    // (0, -59.7, 11.8). The neck (0, -43, -30) stays; every wall point moves outward.
    const glm::dvec3 center{0, -56.0, 0.18};
    const glm::dvec3 dome = displacementAt(*field, center + glm::dvec3(0, 0, 32.5));
    CHECK(dome.z == doctest::Approx(24.1).epsilon(0.06));
    CHECK(std::abs(dome.x) < 0.5);
    const glm::dvec3 side = displacementAt(*field, center + glm::dvec3(42.5, 0, 0));
    CHECK(side.x == doctest::Approx(12.5).epsilon(0.08));
    CHECK(side.z > 0);
    const glm::dvec3 front = displacementAt(*field, center + glm::dvec3(0, -35, 0));
    CHECK(front.y < -10);  // anterior is -y
    CHECK(glm::length(dome) > glm::length(displacementAt(*field, center)) + 5);  // largest at the wall
    CHECK(glm::length(displacementAt(*field, {0, -43, -30})) < 1.5);  // the neck stays on the prostate
    CHECK(glm::length(displacementAt(*field, center + glm::dvec3(0, 0, 32.5 + 38))) < 1e-6);  // beyond the falloff
    for (int c = 0; c < 3; ++c) CHECK(field->at(0, c) == 0.0);  // a corner of its grid
}

TEST_CASE("nodes/image.phantom: pull displacement samples the grown image from this one")
{
    auto f = test::loadYaml(R"(mgr: 1
nodes:
  p: {type: image.phantom, kind: ellipsoid, displacement: {convention: pull},
      ellipsoid: {radii: [40, 30, 25], expand: 1.5}}
  q: {type: image.phantom, kind: ellipsoid, ellipsoid: {radii: [40, 30, 25], expand: 1.5}}
)");
    auto pull = f->evaluateAs<Volume>("p.displacement");
    auto push = f->evaluateAs<Volume>("q.displacement");
    // Push: the wall at x = 40 moves to 60. Pull: the grown image at 60 comes from 40.
    CHECK(displacementAt(*push, {40, 0, 0}).x == doctest::Approx(20).epsilon(0.05));
    CHECK(displacementAt(*pull, {60, 0, 0}).x == doctest::Approx(-20).epsilon(0.05));
    CHECK(displacementAt(*pull, {0, 0, 30}).z == doctest::Approx(-10).epsilon(0.05));
}

TEST_CASE("nodes/image.phantom: the same parameters give the same bytes, another seed other noise")
{
    const std::string scene = R"(mgr: 1
nodes:
  p: {type: image.phantom, kind: pelvis, size: [64, 48, 48], spacing: [6, 6, 5], noise: 20, seed: SEED}
)";
    const auto withSeed = [&scene](const char* seed) {
        std::string s = scene;
        s.replace(s.find("SEED"), 4, seed);
        return s;
    };
    auto a = test::loadYaml(withSeed("7"));
    auto b = test::loadYaml(withSeed("7"));
    auto c = test::loadYaml(withSeed("8"));
    for (const char* port : {"p.intensity", "p.labels", "p.dose", "p.displacement"}) {
        CAPTURE(port);
        CHECK(sameBytes(a->evaluate(port), b->evaluate(port)));
    }
    CHECK_FALSE(sameBytes(a->evaluate("p"), c->evaluate("p")));
    CHECK(sameBytes(a->evaluate("p.labels"), c->evaluate("p.labels")));
}

TEST_CASE("nodes/image.phantom: noise has the standard deviation asked for")
{
    auto f = test::loadYaml(R"(mgr: 1
nodes:
  p: {type: image.phantom, kind: ellipsoid, size: [48, 48, 48], spacing: [2, 2, 2], noise: 25,
      ellipsoid: {radii: [40, 40, 40], value: 100}}
)");
    auto ct = f->evaluateAs<Volume>("p");
    auto labels = f->evaluateAs<Labels>("p.labels");
    double sum = 0, squares = 0;
    std::size_t n = 0;
    for (std::size_t v = 0; v < ct->voxelCount(); ++v) {
        if (labels->at(v) != 1 || glm::length(worldOf(*ct, v)) > 35) continue;  // away from the blended edge
        sum += ct->at(v);
        squares += ct->at(v) * ct->at(v);
        ++n;
    }
    REQUIRE(n > 10000);
    const double mean = sum / static_cast<double>(n);
    CHECK(mean == doctest::Approx(100).epsilon(0.01));
    CHECK(std::sqrt(squares / static_cast<double>(n) - mean * mean) == doctest::Approx(25).epsilon(0.05));
}

TEST_CASE("nodes/image.phantom: an absurd size is refused at its line before allocating")
{
    const SceneError e = test::expectSceneError(R"(mgr: 1
nodes:
  p:
    type: image.phantom
    size: [60000, 60000, 60000]
)");
    CHECK(e.nodeId() == "p");
    CHECK(e.field() == "size");
    CHECK(e.line() == 5);
    CHECK(e.message().find("memory budget") != std::string::npos);
}

TEST_CASE("nodes/image.phantom: an absurdly fine dose grid is refused at dose.spacing")
{
    const SceneError e = test::expectSceneError(R"(mgr: 1
nodes:
  p:
    type: image.phantom
    dose: {spacing: [0.001, 0.001, 0.001]}
)");
    CHECK(e.nodeId() == "p");
    CHECK(e.field() == "dose.spacing");
    CHECK(e.line() == 5);
}

TEST_CASE("nodes/image.phantom: a target off the grid is reported")
{
    const SceneError e = test::expectSceneError(R"(mgr: 1
nodes:
  p: {type: image.phantom, kind: ellipsoid, ellipsoid: {center: [5000, 0, 0]}}
)");
    CHECK(e.nodeId() == "p");
    CHECK(e.field() == "ellipsoid.center");
}

TEST_CASE("nodes/image.phantom: a block for another kind is reported, not ignored")
{
    const SceneError e = test::expectSceneError(R"(mgr: 1
nodes:
  p:
    type: image.phantom
    ellipsoid: {radii: [10, 10, 10]}
)");
    CHECK(e.nodeId() == "p");
    CHECK(e.field() == "ellipsoid");
    CHECK(e.line() == 5);
    CHECK(e.message().find("kind is pelvis") != std::string::npos);
}

TEST_CASE("nodes/image.phantom: an unknown kind is a schema error at its line")
{
    const SceneError e = test::expectSceneError(R"(mgr: 1
nodes:
  p:
    type: image.phantom
    kind: elipsoid
)");
    CHECK(e.nodeId() == "p");
    CHECK(e.line() == 5);
    CHECK(e.message().find("did you mean 'ellipsoid'") != std::string::npos);
}

TEST_CASE("nodes/image.phantom: an unknown key is a schema error")
{
    const SceneError e = test::expectSceneError(R"(mgr: 1
nodes:
  p: {type: image.phantom, pelvis: {bladder_full: 1}}
)");
    CHECK(e.nodeId() == "p");
    CHECK(e.message().find("bladder_fill") != std::string::npos);
}

TEST_CASE("nodes/image.phantom: the demo scene evaluates")
{
    auto f = test::loadFile(MGR_SOURCE_DIR "/scenes/phantom_pelvis.yaml");
    auto labels = f->evaluateAs<Labels>("pelvis.labels");
    CHECK(labels->histogram().size() == 6);  // background and five organs
}

TEST_CASE("nodes/image.phantom: a transform moves intensity, labels and displacement together, the dose stays")
{
    const std::string grid = "kind: ellipsoid, size: [40, 32, 28], spacing: [2, 2, 2], ellipsoid: {radii: [30, 20, 15]}";
    auto f = mgr::test::loadYaml("mgr: 1\nnodes:\n  still: {type: image.phantom, " + grid +
                                 "}\n  moved: {type: image.phantom, " + grid +
                                 ", transform: {rotate: [0, 0, 30], translate: [5, -3, 2]}}\n");
    auto ct0 = f->evaluateAs<Volume>("still.intensity"), ct1 = f->evaluateAs<Volume>("moved.intensity");
    auto l0 = f->evaluateAs<Labels>("still.labels"), l1 = f->evaluateAs<Labels>("moved.labels");
    auto d0 = f->evaluateAs<Volume>("still.displacement"), d1 = f->evaluateAs<Volume>("moved.displacement");
    auto dose0 = f->evaluateAs<Volume>("still.dose"), dose1 = f->evaluateAs<Volume>("moved.dose");

    const RigidMotion motion{{5, -3, 2}, {0, 0, 30}, std::nullopt};
    const glm::dvec3 centre = ct0->geometry.indexToWorld(glm::dvec3(ct0->geometry.size - 1) / 2.0);
    const LabelStats before = statsOf(*l0, 1), after = statsOf(*l1, 1);
    REQUIRE(before.count > 1000);
    CHECK(after.count == before.count);
    CHECK(glm::length(after.centroid - motion.apply(before.centroid, centre)) < 1e-6);
    CHECK(glm::length(l1->geometry.indexToWorld({3, 4, 5}) - motion.apply(l0->geometry.indexToWorld({3, 4, 5}), centre)) < 1e-9);
    CHECK(ct1->geometry.sameGrid(l1->geometry));
    CHECK(ct1->at(ct1->index(20, 16, 14)) == ct0->at(ct0->index(20, 16, 14)));

    // The field moves with the anatomy (about the same centre) and its vectors turn with it.
    CHECK(glm::length(d1->geometry.indexToWorld({0, 0, 0}) - motion.apply(d0->geometry.indexToWorld({0, 0, 0}), centre)) < 1e-9);
    double largest = 0, worst = 0;
    for (std::size_t i = 0; i < d0->voxelCount(); ++i) {
        const glm::dvec3 v0(d0->at(i, 0), d0->at(i, 1), d0->at(i, 2)), v1(d1->at(i, 0), d1->at(i, 1), d1->at(i, 2));
        largest = std::max(largest, glm::length(v0));
        worst = std::max(worst, glm::length(v1 - motion.rotation() * v0));
    }
    CHECK(largest > 1.0);
    CHECK(worst < 1e-4);

    CHECK(dose1->geometry.sameGrid(dose0->geometry));
    CHECK(dose1->range[0].max == dose0->range[0].max);
}

TEST_CASE("nodes/image.phantom: the pelvis's MR-like image tells the prostate from muscle, where its CT barely does")
{
    auto f = test::loadYaml("mgr: 1\nnodes:\n  p: {type: image.phantom, kind: pelvis, size: [96, 96, 80], spacing: [3, 3, 3]}\n");
    const auto labels = f->evaluateAs<Labels>("p.labels");
    const auto ct = f->evaluateAs<Volume>("p.intensity");
    const auto mr = f->evaluateAs<Volume>("p.mr");
    CHECK(mr->geometry.size == ct->geometry.size);
    CHECK(mr->geometry.origin == ct->geometry.origin);
    // Mean values per label over voxels whose neighbours share it (no partial volume).
    auto meanOf = [&](const Volume& v, int label) {
        double sum = 0;
        int n = 0;
        const Geometry& g = v.geometry;
        for (int k = 1; k < g.size.z - 1; ++k)
            for (int j = 1; j < g.size.y - 1; ++j)
                for (int i = 1; i < g.size.x - 1; ++i) {
                    bool deep = true;
                    for (int d = 0; d < 6 && deep; ++d) {
                        glm::ivec3 o(i, j, k);
                        o[d / 2] += d % 2 ? 1 : -1;
                        deep = labels->as<std::uint8_t>()[labels->index(o.x, o.y, o.z)] == label;
                    }
                    if (!deep || labels->as<std::uint8_t>()[labels->index(i, j, k)] != label) continue;
                    sum += v.as<std::int16_t>()[v.index(i, j, k)];
                    ++n;
                }
        REQUIRE(n > 10);
        return sum / n;
    };
    constexpr int kBladder = 3, kProstate = 4;
    const double ctProstate = meanOf(*ct, kProstate), mrProstate = meanOf(*mr, kProstate);
    CHECK(std::abs(ctProstate - 45.0) < 10.0);
    CHECK(mrProstate > 420.0);  // the peripheral zone (640) around the darker central gland (420)
    CHECK(mrProstate < 640.0);
    CHECK(mr->sampleNearest({17, -43, -48}) == doctest::Approx(640.0).epsilon(0.03));
    CHECK(mr->sampleNearest({0, -41, -46}) == doctest::Approx(420.0).epsilon(0.03));
    CHECK(std::abs(ct->sampleNearest({17, -43, -48}) - ct->sampleNearest({0, -41, -46})) < 2.0);  // alike on CT
    CHECK(meanOf(*mr, kBladder) > mrProstate);  // urine brightest
    // In the CT the prostate sits within 10 HU of muscle (40); in the MR far above it (90).
    CHECK(mrProstate - 90.0 > 300.0);
    CHECK(mr->window.has_value());
}
