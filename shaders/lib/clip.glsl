// Clipping (docs/clipping.md): up to MGR_MAX_CLIP half-spaces removed from the picture, each
// (n, w) removing the points x with dot(n, x) + w > 0 (the side its unit normal n points to).
// A compositor's planes and crop box (six planes) arrive here; every template that draws
// geometry or samples requires this library, so volume, planes and surfaces are cut alike.
#define MGR_MAX_CLIP 16
uniform int u_clip_count;
uniform vec4 u_clip[MGR_MAX_CLIP];
uniform float u_cap_depth;  // mm behind a cut face shaded by its normal (0: no caps)

bool mgr_clipped(vec3 world)
{
    for (int k = 0; k < MGR_MAX_CLIP; ++k) {
        if (k >= u_clip_count) break;
        if (dot(u_clip[k].xyz, world) + u_clip[k].w > 0.0) return true;
    }
    return false;
}

// Narrows the ray interval [t0, t1] (x = origin + t dir) to what no clip removes. `cutNormal`
// is the normal of the plane the narrowed interval starts on, or 0 where it starts elsewhere.
void mgr_clip_interval(vec3 origin, vec3 dir, inout float t0, inout float t1, out vec3 cutNormal)
{
    cutNormal = vec3(0.0);
    for (int k = 0; k < MGR_MAX_CLIP; ++k) {
        if (k >= u_clip_count) break;
        float s = dot(u_clip[k].xyz, origin) + u_clip[k].w;  // > 0: the origin is removed
        float rate = dot(u_clip[k].xyz, dir);
        if (abs(rate) < 1e-12) {
            if (s > 0.0) t1 = t0 - 1.0;  // parallel and removed: nothing left
            continue;
        }
        float t = -s / rate;
        if (rate > 0.0) {
            t1 = min(t1, t);             // the ray leaves the kept side here
        } else if (t > t0) {
            t0 = t;                      // the ray enters the kept side here: a cut face
            cutNormal = u_clip[k].xyz;
        }
    }
}

// The normal of a clip that removes `world - depth * dir` (a point `depth` mm toward the eye):
// a sample that near a cut face is a cap sample. 0 when no clip does.
vec3 mgr_cut_normal_near(vec3 world, vec3 dir, float depth)
{
    if (depth <= 0.0) return vec3(0.0);
    vec3 nearer = world - depth * dir;
    for (int k = 0; k < MGR_MAX_CLIP; ++k) {
        if (k >= u_clip_count) break;
        if (dot(u_clip[k].xyz, nearer) + u_clip[k].w > 0.0) return u_clip[k].xyz;
    }
    return vec3(0.0);
}
