// The solid texture value type's info struct (runtime/values/texture3d.cpp). A data input `x`
// of a fragment arrives as a sampler `x` (its wrap mode set on the texture) and one of these
// as `x_info`.

// A solid texture: texture coordinates in [0, 1]^3 are one period.
struct MgrTexture {
    vec3 size;  // texels along p, q, s
};
