#include <doctest/doctest.h>

#include "runtime/model/mesh.h"
#include "tests/support/harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {
const std::string kScene =
    "mgr: 1\nnodes:\n"
    "  ell: {type: image.phantom, kind: ellipsoid, size: [60, 40, 30], spacing: [1, 1, 1], ellipsoid: {radii: [22, 14, 8]}}\n"
    "  slab: {type: shape.medial, fit: {labels: ell.labels, kind: slab, grid: [8, 5]}}\n"
    "  skin: {type: shape.onion, medial: slab.medial, t: 1.0}\n"
    "  outer: {type: shape.onion, medial: slab.medial, t: 0.9}\n"
    "  inner: {type: shape.onion, medial: slab.medial, t: 0.8}\n";

double meanSpokeLength(const Mesh& m)
{
    double sum = 0;
    for (size_t i = 0; i < m.positions.size(); ++i) sum += glm::length(m.positions[i] - m.medial[i]);
    return sum / static_cast<double>(m.positions.size());
}
}  // namespace

TEST_CASE("nodes/shape.onion: layers at t = 0.9 and 0.8 lie that far along the spokes, with their (u, v, t)")
{
    auto f = loadYaml(kScene);
    const auto skin = f->evaluateAs<Mesh>("skin");
    const auto outer = f->evaluateAs<Mesh>("outer");
    const auto inner = f->evaluateAs<Mesh>("inner");
    REQUIRE(skin->positions.size() == outer->positions.size());
    REQUIRE(outer->uvt.size() == outer->positions.size());
    CHECK(meanSpokeLength(*outer) == doctest::Approx(0.9 * meanSpokeLength(*skin)).epsilon(0.01));
    CHECK(meanSpokeLength(*inner) == doctest::Approx(0.8 * meanSpokeLength(*skin)).epsilon(0.01));
    for (const auto& uvt : inner->uvt) CHECK(uvt.z == doctest::Approx(0.8));
    CHECK(inner->area() < outer->area());
    CHECK(outer->area() < skin->area());
    // The same fit: the layers share their medial points.
    CHECK(inner->medial == skin->medial);
}
