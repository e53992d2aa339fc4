#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>

#include "runtime/model/distance_map.h"

using namespace mgr;

namespace {
// The squared distance to the nearest target voxel by looking at every voxel.
float bruteForce(const std::vector<std::uint8_t>& mask, glm::ivec3 size, glm::dvec3 step, glm::ivec3 p)
{
    double best = std::numeric_limits<double>::infinity();
    for (int k = 0; k < size.z; ++k)
        for (int j = 0; j < size.y; ++j)
            for (int i = 0; i < size.x; ++i) {
                if (mask[static_cast<std::size_t>((k * size.y + j) * size.x + i)] != 1) continue;
                const glm::dvec3 d = glm::dvec3(glm::ivec3(i, j, k) - p) * step;
                best = std::min(best, glm::dot(d, d));
            }
    return static_cast<float>(best);
}
}  // namespace

TEST_CASE("runtime/model/distance_map: exact squared distances on an anisotropic grid, as by looking at every voxel")
{
    const glm::ivec3 size{13, 9, 7};
    const glm::dvec3 step{0.7, 1.0, 2.3};
    std::mt19937 random(7);
    for (const double share : {0.02, 0.3, 0.9}) {
        CAPTURE(share);
        std::bernoulli_distribution pick(share);
        std::vector<std::uint8_t> mask(static_cast<std::size_t>(size.x * size.y * size.z));
        for (auto& m : mask) m = pick(random) ? 1 : 0;
        const std::vector<float> d = squaredDistanceMap(mask, size, step, 1);
        int wrong = 0;
        for (int k = 0; k < size.z; ++k)
            for (int j = 0; j < size.y; ++j)
                for (int i = 0; i < size.x; ++i) {
                    const float expected = bruteForce(mask, size, step, {i, j, k});
                    const float got = d[static_cast<std::size_t>((k * size.y + j) * size.x + i)];
                    wrong += std::abs(got - expected) > 1e-4f * (1.0f + expected);
                }
        CHECK(wrong == 0);
    }
}

TEST_CASE("runtime/model/distance_map: one target voxel, and none")
{
    const glm::ivec3 size{5, 4, 3};
    std::vector<std::uint8_t> mask(60, 0);
    mask[static_cast<std::size_t>((2 * 4 + 1) * 5 + 3)] = 1;  // (3, 1, 2)
    const std::vector<float> d = squaredDistanceMap(mask, size, {1, 2, 3}, 1);
    CHECK(d[static_cast<std::size_t>((2 * 4 + 1) * 5 + 3)] == 0.0f);
    CHECK(d[0] == doctest::Approx(9 * 1 + 1 * 4 + 4 * 9));
    const std::vector<float> none = squaredDistanceMap(mask, size, {1, 1, 1}, 2);
    for (float v : none) CHECK(std::isinf(v));
}
