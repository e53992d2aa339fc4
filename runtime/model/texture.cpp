#include "runtime/model/texture.h"

#include <algorithm>
#include <cmath>

#include "runtime/model/volume.h"

namespace mgr {

std::optional<Wrap> wrapFromName(const std::string& name)
{
    if (name == "repeat") return Wrap::Repeat;
    if (name == "mirror") return Wrap::Mirror;
    if (name == "clamp") return Wrap::Clamp;
    return std::nullopt;
}

const char* wrapName(Wrap wrap)
{
    switch (wrap) {
    case Wrap::Repeat: return "repeat";
    case Wrap::Mirror: return "mirror";
    case Wrap::Clamp: return "clamp";
    }
    return "repeat";
}

std::string Texture3D::describe() const
{
    return "texture " + std::to_string(size.x) + " x " + std::to_string(size.y) + " x " + std::to_string(size.z) + " RGBA, " +
           wrapName(wrap);
}

Texture3D Texture3D::allocate(glm::ivec3 size, Wrap wrap)
{
    checkVolumeSize(size, 4, ScalarType::F32, "texture");
    Texture3D t;
    t.size = size;
    t.wrap = wrap;
    t.texels.assign(static_cast<std::size_t>(size.x) * static_cast<std::size_t>(size.y) * static_cast<std::size_t>(size.z), glm::vec4(0.0f));
    return t;
}

float wrapCoordinate(float x, Wrap wrap, int texels)
{
    switch (wrap) {
    case Wrap::Repeat: return x - std::floor(x);
    case Wrap::Mirror: {
        const float m = x - 2.0f * std::floor(0.5f * x);  // [0, 2)
        return m <= 1.0f ? m : 2.0f - m;
    }
    case Wrap::Clamp: {
        const float half = 0.5f / static_cast<float>(texels);
        return std::clamp(x, half, 1.0f - half);
    }
    }
    return x;
}

glm::vec4 Texture3D::sample(const glm::vec3& pqs) const
{
    // Texel coordinates, then the eight neighbours wrapped texel by texel, as GL does.
    glm::ivec3 lo;
    glm::vec3 f;
    for (int a = 0; a < 3; ++a) {
        const float x = wrap == Wrap::Repeat ? pqs[a] : wrapCoordinate(pqs[a], wrap, size[a]);
        const float texel = x * static_cast<float>(size[a]) - 0.5f;
        const float floor = std::floor(texel);
        lo[a] = static_cast<int>(floor);
        f[a] = texel - floor;
    }
    auto fold = [&](int i, int n) {
        if (wrap == Wrap::Repeat) return ((i % n) + n) % n;
        return std::clamp(i, 0, n - 1);
    };
    glm::vec4 sum(0.0f);
    for (int corner = 0; corner < 8; ++corner) {
        glm::ivec3 c;
        float w = 1.0f;
        for (int a = 0; a < 3; ++a) {
            const int step = (corner >> a) & 1;
            c[a] = fold(lo[a] + step, size[a]);
            w *= step ? f[a] : 1.0f - f[a];
        }
        if (w > 0.0f) sum += w * at(c.x, c.y, c.z);
    }
    return sum;
}

}  // namespace mgr
