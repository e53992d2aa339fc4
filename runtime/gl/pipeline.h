#pragma once
// Drawing a program into a framebuffer with its GL state said in one place, as sokol's
// pipelines and Magnum's renderer state do: every draw sets the whole state it depends on, so
// no draw inherits another's blending or depth test. Nodes draw only through this.
#include <optional>

#include "runtime/gl/objects.h"

namespace mgr::gl {

enum class Blend {
    Off,
    PremultipliedOver,  // back to front: dst = src + (1 - src.a) * dst
    Min,                // dst = min(src, dst) per channel: a distance map's nearest
};

enum class Depth {
    Off,     // no depth test, no depth writes
    Always,  // writes the fragment's depth without testing (a ray caster's gl_FragDepth)
    Less,    // tests and writes: the nearest fragment wins (surfaces)
};

enum class Primitive { Triangles, TriangleStrip };

struct Pipeline {
    Blend blend = Blend::Off;
    Depth depth = Depth::Off;
};

// What to clear before drawing: nothing by default (a full-screen pass writes every pixel).
struct Clear {
    std::optional<glm::vec4> color;  // as given: premultiply it yourself
    std::optional<float> depth;
};

struct DrawCall {
    const Framebuffer* target = nullptr;
    const Program* program = nullptr;
    Pipeline pipeline = {};
    Clear clear = {};
    Primitive primitive = Primitive::Triangles;
    int vertices = 3;  // the full-screen triangle
    int instances = 1;
    // A mesh: its vertex array (attributes and 32-bit indices) and `vertices` indices of it.
    // Unset: the context's empty vertex array and gl_VertexID.
    const VertexArray* mesh = nullptr;
};

class Context;

// Binds the target and clears what `c` says.
void clear(const Framebuffer& target, const Clear& c);

// Binds the target and the program, clears, sets the pipeline, draws, and leaves blending
// off. The vertices come from the call's mesh, or else from gl_VertexID (and gl_InstanceID)
// with the context's empty vertex array bound.
void draw(const Context& context, const DrawCall& call);

}  // namespace mgr::gl
