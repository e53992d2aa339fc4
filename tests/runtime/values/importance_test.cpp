#include <doctest/doctest.h>

#include <glm/glm.hpp>

#include <cstring>
#include <sstream>

#include "runtime/engine/value_type.h"
#include "runtime/model/importance.h"
#include "runtime/model/mesh.h"
#include "tests/support/harness.h"

using namespace mgr;

namespace {

// An octahedron of "radius" r about c: closed, counter-clockwise from outside.
Mesh octahedron(glm::vec3 c, float r)
{
    Mesh m;
    m.positions = {c + glm::vec3(r, 0, 0), c - glm::vec3(r, 0, 0), c + glm::vec3(0, r, 0),
                   c - glm::vec3(0, r, 0), c + glm::vec3(0, 0, r), c - glm::vec3(0, 0, r)};
    m.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    return m;
}

}  // namespace

TEST_CASE("importance: the source is the camera reflected through the centre, R = 2C - P, zoomed toward C")
{
    const glm::dvec3 c(10, -4, 3), p(-90, 50, 33);
    CHECK(importanceSource(c, p, 0.0) == 2.0 * c - p);
    const glm::dvec3 half = importanceSource(c, p, 0.5);
    CHECK(glm::length(half - (c + 0.5 * (c - p))) < 1e-9);
    CHECK(glm::length(importanceSource(c, p, 1.0) - c) < 1e-9);
    // Moving toward C the source comes closer: the same sphere subtends a wider frustum.
    CHECK(glm::length(importanceSource(c, p, 0.6) - c) < glm::length(importanceSource(c, p, 0.3) - c));
}

TEST_CASE("importance: a shape's bounding sphere is centred on its volume, not on its vertices' mean")
{
    Mesh m = octahedron({5, 6, 7}, 4);
    Sphere s = boundingSphere(m);
    CHECK(glm::length(s.centre - glm::dvec3(5, 6, 7)) < 1e-6);
    CHECK(s.radius == doctest::Approx(4.0));
    // Vertices crowded near one corner pull their mean, not the centroid of the solid.
    const glm::dvec3 before = s.centre;
    for (int k = 0; k < 20; ++k) m.positions.push_back(m.positions[0] * 0.999f + m.positions[2] * 0.001f);  // unused by faces
    s = boundingSphere(m);
    CHECK(glm::length(s.centre - before) < 1e-6);
}

TEST_CASE("importance: the segment from the source to x crosses a sphere, and how far past each side x is")
{
    const Sphere ball{{0, 0, 0}, 5};
    const glm::dvec3 source(0, 100, 0);
    const SphereShadow behind = sphereShadow(source, ball, {0, -20, 0});
    CHECK(behind.crosses);
    CHECK(behind.behindNear == doctest::Approx(25.0));  // past y = 5
    CHECK(behind.behindFar == doctest::Approx(15.0));   // past y = -5
    const SphereShadow inside = sphereShadow(source, ball, {0, 0, 0});
    CHECK(inside.behindNear > 0.0);
    CHECK(inside.behindFar < 0.0);
    CHECK_FALSE(sphereShadow(source, ball, {8, -20, 0}).crosses);  // the line passes about 8 x 100 / 120 mm from the centre
    CHECK(sphereShadow(source, ball, {4, -20, 0}).crosses);        // and here about 4 x 100 / 120 mm
}

TEST_CASE("importance: the shadow projection frames the sphere from the source")
{
    const Sphere ball{{10, 0, 0}, 6};
    const glm::dvec3 source(10, 80, 0);
    const glm::dmat4 vp = shadowViewProjection(source, ball);
    auto ndc = [&](glm::dvec3 x) {
        const glm::dvec4 c = vp * glm::dvec4(x, 1.0);
        return glm::dvec3(c) / c.w;
    };
    CHECK(glm::length(glm::dvec2(ndc(ball.centre))) < 1e-9);
    // The sphere's rim, seen from the source, lies just inside the map.
    const double d = 80.0, r = 6.0;
    const glm::dvec3 rim = ball.centre + glm::dvec3(r * std::sqrt(d * d - r * r) / d, r * r / d, 0.0);
    CHECK(std::abs(ndc(rim).x) < 1.0);
    CHECK(std::abs(ndc(rim).x) > 0.95);
    CHECK(ndc(rim).z > -1.0);
    CHECK(ndc(rim).z < 1.0);
}

TEST_CASE("importance: a mesh's importance survives the disk cache's record, and a corrupt one is refused")
{
    const ValueTypeDef& def = valueType(Mesh::kType);
    REQUIRE(def.codec);
    Mesh m = octahedron({0, 0, 0}, 3);
    m.importance = Importance{3, true, 0.25};
    std::stringstream record;
    def.codec->write(record, m);
    const auto back = std::dynamic_pointer_cast<const Mesh>(def.codec->read(record));
    REQUIRE(back);
    REQUIRE(back->importance);
    CHECK(back->importance->rank == 3);
    CHECK(back->importance->keepInterior);
    CHECK(back->importance->zoom == 0.25);
    Mesh plain = octahedron({0, 0, 0}, 3);
    std::stringstream none;
    def.codec->write(none, plain);
    CHECK_FALSE(std::dynamic_pointer_cast<const Mesh>(def.codec->read(none))->importance);
    // A rank far past an int's range (a corrupt file) is refused, not cast.
    std::string bytes = record.str();
    const double huge = 1e300;
    std::memcpy(bytes.data() + bytes.size() - 3 * sizeof(double), &huge, sizeof huge);
    std::stringstream corrupt(bytes);
    CHECK_THROWS_AS(def.codec->read(corrupt), IoError);
}
