#include "runtime/model/catalog.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace mgr {

std::string Catalog::describe() const
{
    std::ostringstream out;
    out << table.size() << (table.size() == 1 ? " object" : " objects") << " on " << x2u->geometry.size.x << " x "
        << x2u->geometry.size.y << " x " << x2u->geometry.size.z << " (x2u 4 x uint16), u2x " << u2xSize << " x "
        << u2xSize << " per object:";
    for (const auto& o : table) out << " " << o.id << " " << o.name << " (" << medialKindName(o.kind) << ")";
    return out.str();
}

glm::vec2 splitMapping(float v, float t)
{
    const bool top = v <= 0.5f;
    return {top ? 2.0f * v : 2.0f - 2.0f * v, top ? 0.5f + 0.25f * t : 0.5f - 0.25f * t};
}

glm::vec2 unsplitMapping(float q, float s)
{
    const bool top = s >= 0.5f;
    return {top ? 0.5f * q : 1.0f - 0.5f * q, 4.0f * std::abs(s - 0.5f)};
}

std::string Catalog::probe(double x, double y, double z) const
{
    const Sample s = at({x, y, z});
    if (s.object == 0) return "value:  outside every object's collar (t > 2)\n";
    std::string name;
    for (const auto& o : table)
        if (o.id == s.object) name = o.name;
    char text[200];
    std::snprintf(text, sizeof text, "value:  object %d (%s)  u %.4f  v %.4f  t %.4f%s\n", s.object, name.c_str(), s.u, s.v, s.t,
                  s.t <= 1.0f ? "  inside" : "  in the collar");
    return text;
}

Catalog::Sample Catalog::at(const glm::dvec3& world) const
{
    const glm::dvec3 index = glm::round(x2u->geometry.worldToIndex(world));
    if (!x2u->containsIndex(index)) return {};
    const size_t voxel = x2u->index(static_cast<int>(index.x), static_cast<int>(index.y), static_cast<int>(index.z));
    Sample s;
    s.object = static_cast<int>(x2u->at(voxel, 3));
    if (s.object == 0) return {};
    s.u = static_cast<float>(x2u->at(voxel, 0)) / kCatalogScale;
    const glm::vec2 vt = unsplitMapping(static_cast<float>(x2u->at(voxel, 1)) / kCatalogScale,
                                        static_cast<float>(x2u->at(voxel, 2)) / kCatalogScale);
    s.v = vt.x;
    s.t = vt.y;
    return s;
}

namespace {
// Bilinear in one object's columns (clamped in u, wrapped in v: the ring closes), as GL samples it.
glm::vec3 lookup(const Image2D& map, int column, int size, float u, float v)
{
    const float x = std::clamp(u * size - 0.5f, 0.0f, size - 1.0f);
    const float y = v * size - 0.5f;
    const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
    const float fx = x - x0, fy = y - y0;
    auto at = [&](int i, int j) {
        i = std::clamp(i, 0, size - 1);
        j = ((j % size) + size) % size;
        return glm::vec3(map.at(column + i, j, 0), map.at(column + i, j, 1), map.at(column + i, j, 2));
    };
    return glm::mix(glm::mix(at(x0, y0), at(x0 + 1, y0), fx), glm::mix(at(x0, y0 + 1), at(x0 + 1, y0 + 1), fx), fy);
}
}  // namespace

glm::vec3 Catalog::toWorld(int object, float u, float v, float t) const
{
    for (const auto& o : table)
        if (o.id == object)
            return glm::mix(lookup(*u2xMedial, o.u2xColumn, u2xSize, u, v), lookup(*u2xBoundary, o.u2xColumn, u2xSize, u, v), t);
    return glm::vec3(0.0f);
}

}  // namespace mgr
