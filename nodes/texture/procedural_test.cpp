#include <doctest/doctest.h>

#include <cmath>

#include "runtime/model/texture.h"
#include "tests/support/harness.h"

using namespace mgr;
using namespace mgr::test;

namespace {
std::shared_ptr<const Texture3D> make(const std::string& params)
{
    return loadYaml("mgr: 1\nnodes:\n  t: {type: texture.procedural, size: 32, " + params + "}\n")->evaluateAs<Texture3D>("t");
}

// Mean |difference| of red between texels one apart along `axis`, inside the period and across its face.
struct Steps {
    double inside = 0, across = 0;
};
Steps steps(const Texture3D& t, int axis)
{
    Steps s;
    int nInside = 0, nAcross = 0;
    const glm::ivec3 n = t.size;
    for (int z = 0; z < n.z; ++z)
        for (int y = 0; y < n.y; ++y)
            for (int x = 0; x < n.x; ++x) {
                glm::ivec3 a(x, y, z), b = a;
                b[axis] = (a[axis] + 1) % n[axis];
                const double d = std::abs(t.at(a.x, a.y, a.z).r - t.at(b.x, b.y, b.z).r);
                if (b[axis] == 0) s.across += d, ++nAcross;
                else s.inside += d, ++nInside;
            }
    s.inside /= nInside;
    s.across /= nAcross;
    return s;
}

// Variance of red along lines parallel to `axis`, averaged over the lines.
double varianceAlong(const Texture3D& t, int axis)
{
    double sum = 0;
    int lines = 0;
    const glm::ivec3 n = t.size;
    const int u = (axis + 1) % 3, w = (axis + 2) % 3;
    for (int i = 0; i < n[u]; ++i)
        for (int j = 0; j < n[w]; ++j) {
            double mean = 0, square = 0;
            for (int k = 0; k < n[axis]; ++k) {
                glm::ivec3 c;
                c[axis] = k, c[u] = i, c[w] = j;
                const double r = t.at(c.x, c.y, c.z).r;
                mean += r, square += r * r;
            }
            mean /= n[axis];
            sum += square / n[axis] - mean * mean;
            ++lines;
        }
    return sum / lines;
}
}  // namespace

TEST_CASE("nodes/texture.procedural: every kind tiles (across a face no bigger a step than inside), and stays in its colours")
{
    for (const char* kind : {"noise", "fibres", "bands", "blobs", "strokes"}) {
        CAPTURE(kind);
        const auto t = make(std::string("kind: ") + kind + ", colors: [[0.2, 0, 0, 1], [0.8, 0, 0, 1]]");
        REQUIRE(t->size == glm::ivec3(32));
        double lo = 1, hi = 0;
        for (const auto& v : t->texels) lo = std::min<double>(lo, v.r), hi = std::max<double>(hi, v.r);
        CHECK(lo >= 0.2 - 1e-6);
        CHECK(hi <= 0.8 + 1e-6);
        CHECK(hi - lo > 0.2);  // not flat
        for (int axis = 0; axis < 3; ++axis) {
            CAPTURE(axis);
            const Steps s = steps(*t, axis);
            CHECK(s.across <= 2.0 * s.inside + 0.01);
        }
    }
}

TEST_CASE("nodes/texture.procedural: a seed gives the same texture every time, another seed another one")
{
    const auto a = make("kind: noise, seed: 7"), b = make("kind: noise, seed: 7"), c = make("kind: noise, seed: 8");
    CHECK(a->texels == b->texels);
    CHECK(a->texels != c->texels);
}

TEST_CASE("nodes/texture.procedural: fibres run along p, bands are constant across s's rings, blobs are isotropic")
{
    const auto fibres = make("kind: fibres");
    CHECK(varianceAlong(*fibres, 0) < 0.3 * varianceAlong(*fibres, 1));
    CHECK(varianceAlong(*fibres, 0) < 0.3 * varianceAlong(*fibres, 2));
    const auto bands = make("kind: bands");
    // Along p and q (fixed s: fixed t) nearly constant; along s the rings.
    CHECK(varianceAlong(*bands, 0) < 0.1 * varianceAlong(*bands, 2));
    CHECK(varianceAlong(*bands, 1) < 0.1 * varianceAlong(*bands, 2));
    // Symmetric about the medial locus s = 0.5: the top and bottom sides see the same rings.
    for (int z = 0; z < 16; ++z) CHECK(bands->at(3, 5, z).r == doctest::Approx(bands->at(3, 5, 31 - z).r).epsilon(1e-4));
    const auto blobs = make("kind: blobs");
    const double vx = varianceAlong(*blobs, 0), vy = varianceAlong(*blobs, 1), vz = varianceAlong(*blobs, 2);
    CHECK(vx > 0.5 * vy);
    CHECK(vx < 2.0 * vy);
    CHECK(vz > 0.5 * vy);
}

TEST_CASE("nodes/texture.procedural: an absurd size or an unknown kind is an error at its line")
{
    const SceneError e = expectSceneError("mgr: 1\nnodes:\n  t:\n    type: texture.procedural\n    size: 100000\n");
    CHECK(e.nodeId() == "t");
    CHECK(e.line() == 5);
    const SceneError k = expectSceneError("mgr: 1\nnodes:\n  t:\n    type: texture.procedural\n    kind: plaid\n");
    CHECK(k.line() == 5);
}
