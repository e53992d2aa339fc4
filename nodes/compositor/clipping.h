#pragma once
// What a compositor cuts away (docs/clipping.md): its `clip` planes (each removes the side its
// normal points to), its `crop` box (six planes: what lies outside is removed) and the `cap`
// depth behind a cut face that is lit by the face's normal. The same half-spaces go to the
// compositor's own program and to its surfaces' (shaders/lib/clip.glsl).
#include <glm/glm.hpp>

#include <vector>

#include "runtime/engine/node_context.h"
#include "runtime/gl/objects.h"

namespace mgr {

constexpr int kMaxClips = 16;  // shaders/lib/clip.glsl's MGR_MAX_CLIP

struct Clipping {
    std::vector<glm::vec4> planes;  // (n, w): removes the points x with dot(n, x) + w > 0
    float capDepth = 0.0f;          // mm

    void apply(const gl::Program& program) const;  // u_clip_count, u_clip[k], u_cap_depth
};

// From the node's `clip`, `crop` and (with `caps`) `cap`; a SceneError for a crop box inside
// out or too many planes.
Clipping clippingOf(const NodeContext& c, bool caps = true);
// The same checks without the planes' values (`mgr validate`'s dry pass has none).
void checkClipping(const NodeContext& c);

}  // namespace mgr
