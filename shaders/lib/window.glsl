// Windows cut into a catalog object by ranges of its own (u, v, t) (docs/clipping.md): the
// volume's catalog_window and the surfaces' surface_catalog_window share these. Needs volume.glsl.

// How far (u, v, t) lies outside the window along each coordinate (0 inside it); v on its circle.
vec3 mgr_window_excess(vec3 uvt, float nearest_t, vec2 u, vec2 v, vec2 t)
{
    float eu = max(u.x - uvt.x, uvt.x - u.y);
    float ev;
    if (v.x <= v.y) ev = max(v.x - uvt.y, uvt.y - v.y);
    else ev = uvt.y >= v.x || uvt.y <= v.y ? -1.0 : min(v.x - uvt.y, uvt.y - v.y);
    float et = max(t.x - nearest_t, nearest_t - t.y);
    return max(vec3(eu, ev, et), vec3(0.0));
}

bool mgr_window_holds(vec3 uvt, float nearest_t, vec2 u, vec2 v, vec2 t)
{
    return all(equal(mgr_window_excess(uvt, nearest_t, u, v, t), vec3(0.0)));
}

// (u, v, t) at `world` + `offset` minus at `world` - `offset`, v's on its circle (no jump at
// the seam): trilinear only, two fetches.
vec3 mgr_window_difference(sampler3D x2u, MgrVolume info, vec3 world, vec3 offset)
{
    vec3 ahead = mgr_catalog_unsplit(textureLod(x2u, mgr_volume_tex(info, world + offset), 0.0).rgb);
    vec3 behind = mgr_catalog_unsplit(textureLod(x2u, mgr_volume_tex(info, world - offset), 0.0).rgb);
    vec3 d = ahead - behind;
    d.y = fract(d.y + 0.5) - 0.5;
    return d;
}

// The unit normal of the window face that a sample at `world`, `excess` outside the window,
// lies behind: the world gradient of the coordinate it is furthest outside along, in mm
// (central differences two x2u voxels apart: one voxel apart the fit's small bumps show; six
// fetches); 0 where none is known.
vec3 mgr_window_face_normal(sampler3D x2u, MgrVolume info, vec3 world, vec3 excess)
{
    float h = 2.0 * min(info.spacing.x, min(info.spacing.y, info.spacing.z));
    vec3 dx = mgr_window_difference(x2u, info, world, vec3(h, 0.0, 0.0));
    vec3 dy = mgr_window_difference(x2u, info, world, vec3(0.0, h, 0.0));
    vec3 dz = mgr_window_difference(x2u, info, world, vec3(0.0, 0.0, h));
    vec3 gu = vec3(dx.x, dy.x, dz.x), gv = vec3(dx.y, dy.y, dz.y), gt = vec3(dx.z, dy.z, dz.z);
    vec3 m = vec3(length(gu), length(gv), length(gt));
    // Each coordinate's excess over its change per mm: the distance to its face (h cancels).
    vec3 known = vec3(greaterThan(excess, vec3(0.0))) * vec3(greaterThan(m, vec3(0.0)));
    vec3 mm = mix(vec3(-1.0), excess / max(m, vec3(1e-12)), known);
    vec3 n = vec3(0.0);
    if (mm.x >= 0.0 && mm.x >= mm.y && mm.x >= mm.z) n = gu / m.x;
    else if (mm.y >= 0.0 && mm.y >= mm.z) n = gv / m.y;
    else if (mm.z >= 0.0) n = gt / m.z;
    return n;
}
