// The 2D image value type's info struct (runtime/values/image2d.cpp). A data input `x` of a
// fragment arrives as a sampler `x` and one of these as `x_info`.

// A 2D image; for a transfer function, x spans `domain` in data units.
struct MgrImage {
    vec2 size;    // pixels
    vec2 domain;  // data values at the first and last texel centre
};
