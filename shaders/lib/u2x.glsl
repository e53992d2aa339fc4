// A catalog object's u2x maps (runtime/model/catalog.h; docs/medial.md): the world point at
// (u, v, t) of the object whose maps are columns [column, column + size) of the u2x images,
// mix(medial(u, v), boundary(u, v), t) -- Program 13's form -- bilinear in each map. Clamped
// to the object's columns in u (no bleeding into the next object) and to the rows in v (the
// CPU's Catalog::toWorld wraps v; the two differ within half a pixel of v's seam).
vec3 mgr_u2x(sampler2D medial, sampler2D boundary, MgrImage info, float column, float size, vec3 uvt)
{
    vec2 pixel = vec2(column + clamp(uvt.x * size, 0.5, size - 0.5), clamp(uvt.y * size, 0.5, size - 0.5));
    vec2 tc = pixel / info.size;
    return mix(textureLod(medial, tc, 0.0).xyz, textureLod(boundary, tc, 0.0).xyz, uvt.z);
}
