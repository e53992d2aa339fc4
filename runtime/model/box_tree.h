#pragma once
// A bounding volume hierarchy over axis-aligned boxes (a mesh's faces, say): every pair of boxes
// that overlap, each once, and the boxes a segment passes through. Split at the median along
// the longest side; any mix of box sizes (a uniform grid lists one long face in many cells).
#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

namespace mgr {

struct Box {
    glm::dvec3 lo{0.0}, hi{0.0};
    bool overlaps(const Box& o) const { return !glm::any(glm::lessThan(hi, o.lo)) && !glm::any(glm::lessThan(o.hi, lo)); }
    // Whether the segment from p to q touches the box (slabs).
    bool touches(const glm::dvec3& p, const glm::dvec3& q) const
    {
        double enter = 0, leave = 1;
        for (int a = 0; a < 3; ++a) {
            const double d = q[a] - p[a];
            if (d == 0) {
                if (p[a] < lo[a] || p[a] > hi[a]) return false;
                continue;
            }
            double t0 = (lo[a] - p[a]) / d, t1 = (hi[a] - p[a]) / d;
            if (t0 > t1) std::swap(t0, t1);
            enter = std::max(enter, t0), leave = std::min(leave, t1);
            if (enter > leave) return false;
        }
        return true;
    }
    double volume() const
    {
        const glm::dvec3 d = glm::max(hi - lo, glm::dvec3(0.0));
        return d.x * d.y * d.z;
    }
};

inline Box hull(const Box& a, const Box& b) { return {glm::min(a.lo, b.lo), glm::max(a.hi, b.hi)}; }

// At most `most` boxes covering the given ones: while there are more, the two whose hull adds
// the least volume become their hull.
inline std::vector<Box> mergedBoxes(std::vector<Box> boxes, size_t most)
{
    while (boxes.size() > std::max<size_t>(most, 1)) {
        size_t bestA = 0, bestB = 1;
        double least = 0;
        for (size_t a = 0; a < boxes.size(); ++a)
            for (size_t b = a + 1; b < boxes.size(); ++b) {
                const double added = hull(boxes[a], boxes[b]).volume() - boxes[a].volume() - boxes[b].volume();
                if ((a == 0 && b == 1) || added < least) least = added, bestA = a, bestB = b;
            }
        boxes[bestA] = hull(boxes[bestA], boxes[bestB]);
        boxes.erase(boxes.begin() + static_cast<std::ptrdiff_t>(bestB));
    }
    return boxes;
}

// Items are indices into `boxes`, which must outlive the tree.
class BoxTree {
public:
    BoxTree(const std::vector<Box>& boxes, std::vector<size_t> items) : boxes_(boxes), items_(std::move(items))
    {
        if (!items_.empty()) build(0, items_.size());
    }
    // visit(f, g), f < g, for every two items whose boxes overlap.
    template <class Visit> void pairs(Visit visit) const
    {
        if (!nodes_.empty()) within(0, visit);
    }
    // visit(f) for every item whose box the segment from p to q touches.
    template <class Visit> void along(const glm::dvec3& p, const glm::dvec3& q, Visit visit) const
    {
        if (!nodes_.empty()) through(0, p, q, visit);
    }

private:
    struct Node {
        Box box;
        size_t first = 0, count = 0;  // a leaf's items
        int left = -1, right = -1;
    };
    static constexpr size_t kLeaf = 8;

    int build(size_t first, size_t end)
    {
        const int at = static_cast<int>(nodes_.size());
        nodes_.push_back({});
        Box box = boxes_[items_[first]];
        for (size_t i = first; i < end; ++i) box.lo = glm::min(box.lo, boxes_[items_[i]].lo), box.hi = glm::max(box.hi, boxes_[items_[i]].hi);
        nodes_[static_cast<size_t>(at)].box = box;
        if (end - first <= kLeaf) {
            nodes_[static_cast<size_t>(at)].first = first, nodes_[static_cast<size_t>(at)].count = end - first;
            return at;
        }
        const glm::dvec3 side = box.hi - box.lo;
        const int axis = side.x >= side.y && side.x >= side.z ? 0 : side.y >= side.z ? 1 : 2;
        const size_t middle = first + (end - first) / 2;
        std::nth_element(items_.begin() + static_cast<long>(first), items_.begin() + static_cast<long>(middle), items_.begin() + static_cast<long>(end),
                         [&](size_t a, size_t b) { return boxes_[a].lo[axis] + boxes_[a].hi[axis] < boxes_[b].lo[axis] + boxes_[b].hi[axis]; });
        const int left = build(first, middle), right = build(middle, end);
        nodes_[static_cast<size_t>(at)].left = left, nodes_[static_cast<size_t>(at)].right = right;
        return at;
    }
    const Node& node(int i) const { return nodes_[static_cast<size_t>(i)]; }
    template <class Visit> void within(int n, Visit& visit) const
    {
        const Node& a = node(n);
        if (a.left < 0) {
            for (size_t x = a.first; x < a.first + a.count; ++x)
                for (size_t y = x + 1; y < a.first + a.count; ++y) test(items_[x], items_[y], visit);
            return;
        }
        within(a.left, visit);
        within(a.right, visit);
        across(a.left, a.right, visit);
    }
    template <class Visit> void across(int m, int n, Visit& visit) const
    {
        const Node &a = node(m), &b = node(n);
        if (!a.box.overlaps(b.box)) return;
        const bool aLeaf = a.left < 0, bLeaf = b.left < 0;
        if (aLeaf && bLeaf) {
            for (size_t x = a.first; x < a.first + a.count; ++x)
                for (size_t y = b.first; y < b.first + b.count; ++y) test(items_[x], items_[y], visit);
        } else if (bLeaf || (!aLeaf && extent(a.box) >= extent(b.box))) {  // the larger is split
            across(a.left, n, visit);
            across(a.right, n, visit);
        } else {
            across(m, b.left, visit);
            across(m, b.right, visit);
        }
    }
    template <class Visit> void test(size_t f, size_t g, Visit& visit) const
    {
        if (boxes_[f].overlaps(boxes_[g])) visit(std::min(f, g), std::max(f, g));
    }
    template <class Visit> void through(int n, const glm::dvec3& p, const glm::dvec3& q, Visit& visit) const
    {
        const Node& a = node(n);
        if (!a.box.touches(p, q)) return;
        if (a.left >= 0) {
            through(a.left, p, q, visit);
            through(a.right, p, q, visit);
            return;
        }
        for (size_t x = a.first; x < a.first + a.count; ++x)
            if (boxes_[items_[x]].touches(p, q)) visit(items_[x]);
    }
    static double extent(const Box& b) { return glm::dot(b.hi - b.lo, glm::dvec3(1.0)); }

    const std::vector<Box>& boxes_;
    std::vector<size_t> items_;
    std::vector<Node> nodes_;
};

}  // namespace mgr
