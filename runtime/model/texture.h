#pragma once
// Solid textures: small RGBA volumes indexed by texture coordinates (p, q, s) in [0, 1]^3 per
// period, not placed in the world. The fragments that read them compute the coordinates from
// a world position or from object coordinates (u, v, t) through a texture transform
// (docs/appearance.md); the wrap mode says what lies outside one period.
#include <glm/glm.hpp>

#include <optional>
#include <string>
#include <vector>

#include "runtime/engine/port.h"

namespace mgr {

enum class Wrap { Repeat, Mirror, Clamp };

std::optional<Wrap> wrapFromName(const std::string& name);
const char* wrapName(Wrap wrap);

class Texture3D : public PortValue {
public:
    glm::ivec3 size{0};
    std::vector<glm::vec4> texels;  // x fastest, then y, then z; colour and alpha in [0, 1]
    Wrap wrap = Wrap::Repeat;

    static constexpr PortType kType{"texture3d"};
    PortType type() const override { return kType; }
    std::string describe() const override;

    // Refuses sizes beyond the memory budget before allocating (IoError).
    static Texture3D allocate(glm::ivec3 size, Wrap wrap);
    std::size_t index(int x, int y, int z) const
    {
        return (static_cast<std::size_t>(z) * static_cast<std::size_t>(size.y) + static_cast<std::size_t>(y)) *
                   static_cast<std::size_t>(size.x) + static_cast<std::size_t>(x);
    }
    glm::vec4& at(int x, int y, int z) { return texels[index(x, y, z)]; }
    const glm::vec4& at(int x, int y, int z) const { return texels[index(x, y, z)]; }
    // Trilinear at texture coordinates, wrapped as the GPU wraps them (texel centres at (i + 0.5) / n).
    glm::vec4 sample(const glm::vec3& pqs) const;
};

// A texture coordinate wrapped into [0, 1] by the mode (repeat: fract; mirror: every other
// period reflected; clamp: held at the edge texel's centre for `texels` texels).
float wrapCoordinate(float x, Wrap wrap, int texels);

}  // namespace mgr
