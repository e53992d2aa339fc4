#include "nodes/compositor/clipping.h"

#include <string>

#include "runtime/base/text.h"
#include "runtime/model/plane.h"

namespace mgr {

void Clipping::apply(const gl::Program& p) const
{
    p.set("u_clip_count", static_cast<int>(planes.size()));
    for (size_t k = 0; k < planes.size(); ++k) p.set("u_clip[" + std::to_string(k) + "]", planes[k]);
    p.set("u_cap_depth", capDepth);
}

namespace {
// The crop box's six planes; a SceneError for a box inside out.
std::vector<glm::vec4> cropPlanes(const NodeContext& c)
{
    std::vector<glm::vec4> out;
    if (c.has("crop")) {
        const glm::dvec3 lo = c.vec3("crop.min"), hi = c.vec3("crop.max");
        for (int axis = 0; axis < 3; ++axis) {
            if (!(lo[axis] < hi[axis]))
                throw c.error("crop", std::string("the box's min must be below its max on every axis (") + "xyz"[axis] + ": " +
                                          formatNumber(lo[axis]) + " >= " + formatNumber(hi[axis]) + ")");
            glm::vec3 n(0.0f);
            n[axis] = -1.0f;  // below min is removed
            out.emplace_back(n, static_cast<float>(lo[axis]));
            n[axis] = 1.0f;   // above max is removed
            out.emplace_back(n, static_cast<float>(-hi[axis]));
        }
    }
    return out;
}

void checkCount(const NodeContext& c, size_t planes)
{
    if (planes > static_cast<size_t>(kMaxClips))
        throw c.error("clip", "at most " + std::to_string(kMaxClips) + " clipping planes, a crop box counting six; this has " +
                                  std::to_string(planes));
}
}  // namespace

void checkClipping(const NodeContext& c) { checkCount(c, c.inputCount("clip") + cropPlanes(c).size()); }

Clipping clippingOf(const NodeContext& c, bool caps)
{
    Clipping out;
    for (size_t i = 0; i < c.inputCount("clip"); ++i) {
        const auto& plane = c.inputAs<Plane>("clip", i);
        out.planes.emplace_back(glm::vec3(plane.normal), static_cast<float>(-glm::dot(plane.normal, plane.point)));
    }
    const std::vector<glm::vec4> crop = cropPlanes(c);
    out.planes.insert(out.planes.end(), crop.begin(), crop.end());
    checkCount(c, out.planes.size());
    out.capDepth = caps ? static_cast<float>(c.number("cap")) : 0.0f;
    return out;
}

}  // namespace mgr
