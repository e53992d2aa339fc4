#include <doctest/doctest.h>

#include <algorithm>
#include <random>
#include <set>
#include <utility>

#include "runtime/model/box_tree.h"

using namespace mgr;

namespace {

// Boxes of sizes from a hundredth to a half of the field, as a mesh's faces may be: many
// small, some long.
std::vector<Box> randomBoxes(size_t n, unsigned seed)
{
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> at(0.0, 10.0), size(0.0, 1.0);
    std::vector<Box> boxes;
    for (size_t i = 0; i < n; ++i) {
        const glm::dvec3 lo(at(random), at(random), at(random));
        const double s = std::pow(size(random), 4.0) * 5.0 + 0.1;
        boxes.push_back({lo, lo + s * glm::dvec3(size(random), size(random), size(random))});
    }
    return boxes;
}

}  // namespace

TEST_CASE("runtime/model/box_tree: every overlapping pair once, and the boxes a segment touches, as testing each would find")
{
    const std::vector<Box> boxes = randomBoxes(700, 7);
    std::vector<size_t> items;
    for (size_t i = 0; i < boxes.size(); i += 1 + i % 3) items.push_back(i);  // not every box
    const BoxTree tree(boxes, items);
    std::set<std::pair<size_t, size_t>> expected, found;
    for (size_t x = 0; x < items.size(); ++x)
        for (size_t y = x + 1; y < items.size(); ++y)
            if (boxes[items[x]].overlaps(boxes[items[y]])) expected.insert({std::min(items[x], items[y]), std::max(items[x], items[y])});
    size_t visits = 0;
    tree.pairs([&](size_t f, size_t g) {
        CHECK(f < g);
        found.insert({f, g});
        ++visits;
    });
    CHECK(expected.size() > 300);
    CHECK(found == expected);
    CHECK(visits == expected.size());  // each once

    std::mt19937 random(3);
    std::uniform_real_distribution<double> at(-2.0, 12.0);
    for (int s = 0; s < 50; ++s) {
        const glm::dvec3 p(at(random), at(random), at(random)), q(at(random), at(random), at(random));
        std::set<size_t> touched, want;
        for (const size_t i : items)
            if (boxes[i].touches(p, q)) want.insert(i);
        tree.along(p, q, [&](size_t i) { touched.insert(i); });
        CHECK(touched == want);
    }
    // The segment test itself: through a box, short of it, and along one of its faces.
    const Box unit{glm::dvec3(0.0), glm::dvec3(1.0)};
    CHECK(unit.touches({-1, 0.5, 0.5}, {2, 0.5, 0.5}));
    CHECK_FALSE(unit.touches({-1, 0.5, 0.5}, {-0.1, 0.5, 0.5}));
    CHECK(unit.touches({-1, 1.0, 0.5}, {2, 1.0, 0.5}));
    CHECK_FALSE(unit.touches({-1, 1.5, 0.5}, {2, 1.5, 0.5}));
    CHECK_FALSE(unit.touches({-1, -1, 0.5}, {0.4, 3, 0.5}));  // passes beside a corner
}

TEST_CASE("runtime/model/box_tree: merged boxes are at most as many as asked, cover every box, and join the nearest first")
{
    const std::vector<Box> boxes = randomBoxes(40, 7);
    for (size_t most : {1u, 5u, 16u, 40u, 60u}) {
        const std::vector<Box> merged = mergedBoxes(boxes, most);
        CHECK(merged.size() == std::min<size_t>(most, boxes.size()));
        for (const Box& b : boxes) {
            const bool covered = std::any_of(merged.begin(), merged.end(), [&](const Box& m) {
                return glm::all(glm::lessThanEqual(m.lo, b.lo)) && glm::all(glm::lessThanEqual(b.hi, m.hi));
            });
            CHECK(covered);
        }
    }
    // Two tight pairs far apart: two boxes are each pair's hull, not a hull across the gap.
    const std::vector<Box> pairs{{glm::dvec3(0), glm::dvec3(1)}, {glm::dvec3(1.5, 0, 0), glm::dvec3(2.5, 1, 1)},
                                 {glm::dvec3(100, 0, 0), glm::dvec3(101, 1, 1)}, {glm::dvec3(100, 1.5, 0), glm::dvec3(101, 2.5, 1)}};
    const std::vector<Box> two = mergedBoxes(pairs, 2);
    REQUIRE(two.size() == 2);
    CHECK(two[0].volume() + two[1].volume() == doctest::Approx(5.0));
}
