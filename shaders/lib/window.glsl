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

// The world gradients of u, v and t at `world` (per mm, central differences two x2u voxels
// apart: one voxel apart the fit's small bumps show); v's differences are taken on its circle, so the seam does not jump.
void mgr_window_gradients(sampler3D x2u, MgrVolume info, vec3 world, out vec3 grad[3])
{
    float h = 2.0 * min(info.spacing.x, min(info.spacing.y, info.spacing.z));
    for (int axis = 0; axis < 3; ++axis) {
        vec3 step = vec3(0.0);
        step[axis] = h;
        int id;
        float nt;
        vec3 d = mgr_catalog_uvt(x2u, info, world + step, id, nt) - mgr_catalog_uvt(x2u, info, world - step, id, nt);
        d.y = fract(d.y + 0.5) - 0.5;
        for (int c = 0; c < 3; ++c) grad[c][axis] = d[c] / (2.0 * h);
    }
}
