// The volume and labels value types' info struct (runtime/values/volume.cpp). A data input `x`
// of a fragment arrives as a sampler `x` and one of these as `x_info`.

// A volume on the GPU: how world millimetres map to its texture, and texels back to data units.
struct MgrVolume {
    mat4 world_to_tex;  // world (mm, LPS) -> texture [0,1]^3; voxel centres at (i + 0.5) / n
    vec3 size;          // voxels along i, j, k
    vec3 spacing;       // mm
    float scale;        // data value = texel * scale + offset (16-bit textures are normalized)
    float offset;
    vec2 range;         // smallest and largest data value
};
