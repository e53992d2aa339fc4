#include <doctest/doctest.h>

#include <limits>

#include <cmath>

#include "runtime/engine/scene_error.h"
#include "tests/support/harness.h"

using namespace mgr;

TEST_CASE("runtime/volume: index and world round-trip through spacing, origin and direction")
{
    Geometry g;
    g.size = {10, 20, 30};
    g.spacing = {0.5, 0.75, 2.0};
    g.origin = {10, -20, 5};
    g.direction = glm::dmat3(-1, 0, 0, 0, -1, 0, 0, 0, 1);  // columns: i -> -x, j -> -y, k -> +z (NIfTI from ITK)
    const glm::dvec3 world = g.indexToWorld({2, 4, 1});
    CHECK(world.x == doctest::Approx(10 - 1.0));
    CHECK(world.y == doctest::Approx(-20 - 3.0));
    CHECK(world.z == doctest::Approx(5 + 2.0));
    const glm::dvec3 back = g.worldToIndex(world);
    CHECK(back.x == doctest::Approx(2));
    CHECK(back.y == doctest::Approx(4));
    CHECK(back.z == doctest::Approx(1));
}

TEST_CASE("runtime/volume: trilinear sampling interpolates between voxel centres")
{
    Geometry g;
    g.size = {4, 4, 4};
    g.spacing = {2, 2, 2};
    const Volume v = test::makeVolume(g, ScalarType::F32, [](int i, int j, int k) { return i + 10.0 * j + 100.0 * k; });
    CHECK(v.sampleLinear({1.0, 0, 0}) == doctest::Approx(0.5));   // halfway from i=0 to i=1
    CHECK(v.sampleLinear({3.0, 3.0, 5.0}) == doctest::Approx(1.5 + 15 + 250));
    CHECK(v.sampleNearest({2.9, 0, 0}) == doctest::Approx(1.0));
    CHECK(std::isnan(v.sampleLinear({-1.5, 0, 0})));  // beyond the half-voxel border
    // A NaN position is outside the grid, not an index computed from it.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    CHECK_FALSE(v.containsIndex({nan, 0.0, 0.0}));
    CHECK(std::isnan(v.sampleNearest({0.0, nan, 0.0})));
    CHECK(v.range[0].max == doctest::Approx(333));
}

TEST_CASE("runtime/volume: absurd sizes are refused before allocating")
{
    Geometry g;
    g.size = {100000, 100000, 100000};
    CHECK_THROWS_AS(Volume::allocate(g, ScalarType::I16), IoError);
    g.size = {0, 4, 4};
    CHECK_THROWS_AS(Volume::allocate(g, ScalarType::I16), IoError);
}

TEST_CASE("runtime/volume: integer stores round and clamp")
{
    Geometry g;
    g.size = {3, 1, 1};
    Volume v = Volume::allocate(g, ScalarType::U8);
    v.set(0, 0, 300);
    v.set(1, 0, -4);
    v.set(2, 0, 2.6);
    CHECK(v.at(0) == 255);
    CHECK(v.at(1) == 0);
    CHECK(v.at(2) == 3);
}

TEST_CASE("runtime/volume: palette colors are distinct and label 0 is transparent")
{
    CHECK(paletteColor(0).a == 0.0f);
    const glm::vec4 a = paletteColor(1), b = paletteColor(2);
    CHECK(glm::length(glm::vec3(a) - glm::vec3(b)) > 0.2f);
}

TEST_CASE("runtime/volume: a rigid motion turns the grid about its centre, then moves it")
{
    Geometry g;
    g.size = {11, 21, 5};
    g.spacing = {1, 2, 3};
    g.origin = {-5, -20, 0};
    const glm::dvec3 centre = g.indexToWorld(glm::dvec3(g.size - 1) / 2.0);
    const Geometry turned = rigidlyMoved(g, RigidMotion{{0, 0, 0}, {0, 0, 90}, std::nullopt});
    CHECK(glm::length(turned.indexToWorld(glm::dvec3(g.size - 1) / 2.0) - centre) < 1e-9);
    // +x of the index grid now runs along world +y.
    const glm::dvec3 along = turned.indexToWorld({1, 0, 0}) - turned.indexToWorld({0, 0, 0});
    CHECK(glm::length(along - glm::dvec3(0, 1, 0)) < 1e-9);
    const Geometry moved = rigidlyMoved(g, RigidMotion{{3, -4, 5}, {0, 0, 0}, std::nullopt});
    CHECK(glm::length(moved.origin - (g.origin + glm::dvec3(3, -4, 5))) < 1e-9);
    CHECK(moved.direction == g.direction);
}

TEST_CASE("runtime/volume: with a center, grids of different extent turn together about it")
{
    Geometry small, large;
    small.size = {5, 5, 5};
    small.origin = {10, 0, 0};
    large.size = {40, 30, 20};
    large.spacing = {0.5, 1, 2};
    large.origin = {-7, 3, -11};
    const RigidMotion motion{{1, 2, 3}, {10, -20, 30}, glm::dvec3(4, 5, 6)};
    const Geometry a = rigidlyMoved(small, motion), b = rigidlyMoved(large, motion);
    // A world point given by either grid's index lands where the motion takes it.
    for (const glm::dvec3 index : {glm::dvec3(0, 0, 0), glm::dvec3(4, 1, 3)}) {
        CHECK(glm::length(a.indexToWorld(index) - motion.apply(small.indexToWorld(index), {})) < 1e-9);
        CHECK(glm::length(b.indexToWorld(index) - motion.apply(large.indexToWorld(index), {})) < 1e-9);
    }
    // The pivot stays put; another point keeps its distance to it.
    CHECK(glm::length(motion.apply({4, 5, 6}, {}) - glm::dvec3(5, 7, 9)) < 1e-9);
    CHECK(glm::length(motion.apply({0, 0, 0}, {}) - glm::dvec3(5, 7, 9)) == doctest::Approx(glm::length(glm::dvec3(4, 5, 6))));
}
