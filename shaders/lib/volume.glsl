// Sampling volumes in world coordinates (mm). Texture coordinates come from each volume's own
// index-to-world transform, so volumes of different grids line up by physical position.

vec3 mgr_volume_tex(MgrVolume v, vec3 world)
{
    return (v.world_to_tex * vec4(world, 1.0)).xyz;
}

bool mgr_volume_inside(MgrVolume v, vec3 world)
{
    vec3 t = mgr_volume_tex(v, world);
    return all(greaterThanEqual(t, vec3(0.0))) && all(lessThanEqual(t, vec3(1.0)));
}


// Trilinear at a texture coordinate, in data units (HU for CT). textureLod, not texture:
// volumes have no mipmaps, and a software rasterizer pays for the derivatives texture() takes.
float mgr_volume_value_at(sampler3D s, MgrVolume v, vec3 tex)
{
    return textureLod(s, tex, 0.0).r * v.scale + v.offset;
}

bool mgr_volume_inside_at(vec3 tex)
{
    return all(greaterThanEqual(tex, vec3(0.0))) && all(lessThanEqual(tex, vec3(1.0)));
}

// Trilinear at a world position, in data units.
float mgr_volume_value(sampler3D s, MgrVolume v, vec3 world)
{
    return mgr_volume_value_at(s, v, mgr_volume_tex(v, world));
}

// Central differences along the world axes, one voxel apart: data units per mm. Computed on
// the fly (6 fetches) rather than stored, see docs/rendering.md.
vec3 mgr_volume_gradient(sampler3D s, MgrVolume v, vec3 world)
{
    float h = min(v.spacing.x, min(v.spacing.y, v.spacing.z));
    vec3 g;
    g.x = mgr_volume_value(s, v, world + vec3(h, 0, 0)) - mgr_volume_value(s, v, world - vec3(h, 0, 0));
    g.y = mgr_volume_value(s, v, world + vec3(0, h, 0)) - mgr_volume_value(s, v, world - vec3(0, h, 0));
    g.z = mgr_volume_value(s, v, world + vec3(0, 0, h)) - mgr_volume_value(s, v, world - vec3(0, 0, h));
    return g / (2.0 * h);
}

// The label of the voxel nearest to `world`; 0 outside the volume. Labels are integer
// textures and never interpolated.
int mgr_labels_value(usampler3D s, MgrVolume v, vec3 world)
{
    vec3 t = mgr_volume_tex(v, world);
    if (any(lessThan(t, vec3(0.0))) || any(greaterThanEqual(t, vec3(1.0)))) return 0;
    return int(texelFetch(s, ivec3(floor(t * v.size)), 0).r);
}

// The scene catalog's x2u (4 x uint16: u, q, s, object; runtime/model/catalog.h) at a world position:
// (u, v, t) from trilinear (u, q, s), undoing the seed's split mapping; the object from the
// nearest voxel (ids are never interpolated); 0 outside.
vec3 mgr_catalog_unsplit(vec3 uqs)
{
    bool top = uqs.z >= 0.5;
    return vec3(uqs.x, top ? 0.5 * uqs.y : 1.0 - 0.5 * uqs.y, 4.0 * abs(uqs.z - 0.5));
}

// `nearest_t` is the nearest voxel's own t: where a slab's top and bottom meet at its crest
// the split mapping jumps, and an interpolated t there can read far too small. Decide inside
// or outside by nearest_t; colour by the interpolated coordinates.
vec3 mgr_catalog_uvt(sampler3D x2u, MgrVolume info, vec3 world, out int object, out float nearest_t)
{
    vec3 t = mgr_volume_tex(info, world);
    object = 0;
    nearest_t = 3.0;
    if (!mgr_volume_inside_at(t)) return vec3(0.0);
    vec4 nearest = texelFetch(x2u, ivec3(clamp(floor(t * info.size), vec3(0.0), info.size - 1.0)), 0);
    object = int(round(nearest.a * 65535.0));
    nearest_t = object > 0 ? mgr_catalog_unsplit(nearest.rgb).z : 3.0;
    return mgr_catalog_unsplit(textureLod(x2u, t, 0.0).rgb);
}

// The object and its own t at the catalog voxel nearest to a world position (one fetch; 0 and
// 3 outside the map), as mgr_catalog_uvt decides inside or outside.
void mgr_catalog_nearest(sampler3D x2u, MgrVolume info, vec3 world, out int object, out float nearest_t)
{
    vec3 t = mgr_volume_tex(info, world);
    object = 0;
    nearest_t = 3.0;
    if (!mgr_volume_inside_at(t)) return;
    vec4 nearest = texelFetch(x2u, ivec3(clamp(floor(t * info.size), vec3(0.0), info.size - 1.0)), 0);
    object = int(round(nearest.a * 65535.0));
    nearest_t = object > 0 ? mgr_catalog_unsplit(nearest.rgb).z : 3.0;
}

// The catalog's split texture coordinates at a world position (the seed's Eqn. 6, read as
// q = 2 - 2v on the bottom): p = u, q = 2v (top) or 2 - 2v (bottom), s = 0.5 + t/2 (top) or
// 0.5 - t/2 (bottom), trilinear in the x2u map's own (u, q, s) -- so a texture read through
// them does not interpolate across the medial sheet or the seam (one fetch).
vec3 mgr_catalog_split_at(sampler3D x2u, MgrVolume info, vec3 world)
{
    vec3 uqs = textureLod(x2u, mgr_volume_tex(info, world), 0.0).rgb;  // s stored as 0.5 +- t/4 (t up to 2: the collar)
    return vec3(uqs.x, uqs.y, 2.0 * uqs.z - 0.5);
}

// Both: the split coordinates, with `object` and `nearest_t` as mgr_catalog_nearest gives them.
vec3 mgr_catalog_split(sampler3D x2u, MgrVolume info, vec3 world, out int object, out float nearest_t)
{
    mgr_catalog_nearest(x2u, info, world, object, nearest_t);
    return object > 0 ? mgr_catalog_split_at(x2u, info, world) : vec3(0.0);
}
