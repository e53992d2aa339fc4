#include "runtime/model/contours.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace mgr {
namespace {

constexpr double kFlat = 0.25;   // voxels a planar contour may wander off its slice plane
constexpr double kSamePlane = 0.01;  // voxels between planes counted as one

// A contour in index space: the axis it is flat along, its level there, and the points.
struct IndexContour {
    int axis = 2;
    double level = 0;
    std::vector<glm::dvec3> points;
};

IndexContour toIndex(const Contour& contour, const Geometry& grid, std::size_t number)
{
    IndexContour out;
    glm::dvec3 lo(1e300), hi(-1e300);
    for (const auto& p : contour) {
        out.points.push_back(grid.worldToIndex(p));
        lo = glm::min(lo, out.points.back());
        hi = glm::max(hi, out.points.back());
    }
    const glm::dvec3 extent = hi - lo;
    out.axis = extent.x <= extent.y && extent.x <= extent.z ? 0 : extent.y <= extent.z ? 1 : 2;
    if (extent[out.axis] > kFlat) {
        std::ostringstream text;
        text << "contour " << number + 1 << " is not in a slice plane of the reference grid (it spans " << extent[out.axis]
             << " voxels across the flattest axis): resample the reference to the contours' orientation";
        throw ContourError(text.str());
    }
    out.level = 0.5 * (lo[out.axis] + hi[out.axis]);
    return out;
}

// Voxel centres (integer indices) along `along` inside an odd number of the polygons, row by
// row along `across`, on one slice.
void fillSlice(const std::vector<const IndexContour*>& polygons, int along, int across, const glm::ivec3& size,
               const std::function<void(int, int)>& inside)
{
    double lo = 1e300, hi = -1e300;
    for (const auto* p : polygons)
        for (const auto& q : p->points) lo = std::min(lo, q[across]), hi = std::max(hi, q[across]);
    const int first = std::max(0, static_cast<int>(std::ceil(lo))), last = std::min(size[across] - 1, static_cast<int>(std::floor(hi)));
    std::vector<double> crossings;
    for (int row = first; row <= last; ++row) {
        crossings.clear();
        for (const auto* p : polygons)
            for (std::size_t i = 0; i < p->points.size(); ++i) {
                const glm::dvec3& a = p->points[i];
                const glm::dvec3& b = p->points[(i + 1) % p->points.size()];
                if ((a[across] <= row) == (b[across] <= row)) continue;  // half-open: a vertex on the row counts once
                crossings.push_back(a[along] + (row - a[across]) * (b[along] - a[along]) / (b[across] - a[across]));
            }
        std::sort(crossings.begin(), crossings.end());
        for (std::size_t i = 0; i + 1 < crossings.size(); i += 2) {
            const int from = std::max(0, static_cast<int>(std::ceil(crossings[i])));
            const int to = std::min(size[along] - 1, static_cast<int>(std::ceil(crossings[i + 1])) - 1);
            for (int at = from; at <= to; ++at) inside(at, row);
        }
    }
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

}  // namespace

void fillContours(const std::vector<Contour>& contours, const Geometry& grid, const std::function<void(std::size_t)>& inside)
{
    if (contours.empty()) return;
    std::vector<IndexContour> flat;
    for (std::size_t i = 0; i < contours.size(); ++i) flat.push_back(toIndex(contours[i], grid, i));
    const int axis = flat.front().axis;
    for (std::size_t i = 0; i < flat.size(); ++i)
        if (flat[i].axis != axis) throw ContourError("contour " + std::to_string(i + 1) + " lies in another plane orientation than contour 1");
    // Planes by level, with the contours on each.
    std::map<double, std::vector<const IndexContour*>> planes;
    for (const auto& c : flat) {
        auto near = planes.lower_bound(c.level - kSamePlane);
        if (near != planes.end() && near->first <= c.level + kSamePlane) near->second.push_back(&c);
        else planes[c.level].push_back(&c);
    }
    std::vector<double> levels, gaps;
    for (const auto& [level, polygons] : planes) levels.push_back(level);
    for (std::size_t i = 1; i < levels.size(); ++i) gaps.push_back(levels[i] - levels[i - 1]);
    const double reach = gaps.empty() ? 0.5 : 0.5 * median(gaps);
    const int along = axis == 0 ? 1 : 0, across = axis == 2 ? 1 : 2;
    const glm::ivec3 size = grid.size;
    for (int slice = 0; slice < size[axis]; ++slice) {
        // The nearest plane, if the slice lies in its slab.
        auto above = planes.lower_bound(slice);
        auto nearest = above;
        if (above == planes.end() || (above != planes.begin() && slice - std::prev(above)->first <= above->first - slice))
            nearest = std::prev(above);
        if (std::abs(nearest->first - slice) > reach + 1e-9) continue;
        fillSlice(nearest->second, along, across, size, [&](int a, int b) {
            glm::ivec3 index;
            index[axis] = slice, index[along] = a, index[across] = b;
            inside((static_cast<std::size_t>(index.z) * static_cast<std::size_t>(size.y) + static_cast<std::size_t>(index.y)) *
                       static_cast<std::size_t>(size.x) +
                   static_cast<std::size_t>(index.x));
        });
    }
}

}  // namespace mgr
