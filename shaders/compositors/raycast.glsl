/*--- mgr-compositor
name: raycast
doc: Front-to-back ray casting through the primary volume's box, one sample every step mm.
builtins: ray_builtins  # shaders/compositors/ray_builtins.yaml
nodes: [compositor.raycast]
requires: [clip, importance]  # shaders/lib: the compositor's planes and crop box; importance culling
sinks:
  position: {type: vec3, after: warp, doc: "A warp fragment output (vec3): where each sample is really taken."}
  color: {type: vec4, after: shade, doc: "The fragment output (vec4) that is each sample's colour and opacity."}
  accumulated: {type: vec4, after: composite, doc: "A composite fragment output (vec4) replacing front-to-back 'over' (e.g. MIP)."}
needs: [color, accumulated]  # at least one of them
regions: ray_in_regions  # true in the stretch where a ray crosses the region-bounded fragments' boxes
---*/
#version 450 core
#pragma mgr_declarations

uniform float u_time;  // FrameRequest.time, [0, 1]

uniform mat4 u_inverse_view_projection;
uniform mat4 u_view_projection;
uniform vec3 u_eye;
uniform mat4 u_box_world_to_tex;  // the primary volume: the ray is clipped to its box
uniform float u_step;             // mm
uniform float u_unit;             // mm: a classify alpha is the opacity of this much material
uniform int u_max_steps;
uniform float u_jitter;           // 0..1 of a step, hashed per pixel
uniform uint u_seed;
uniform float u_termination;      // stop once accumulated alpha reaches this
uniform vec4 u_background;
uniform sampler3D u_occupancy;    // per brick: 1 if anything there may be visible
uniform vec3 u_bricks;            // bricks along i, j, k
uniform vec3 u_brick_scale;       // texture coordinate -> brick coordinate
uniform int u_skip_empty;
uniform sampler3D u_coarse;       // per block of bricks: 1 if any brick in it is occupied
uniform vec3 u_coarse_blocks;     // blocks along i, j, k
uniform float u_coarse_factor;    // bricks per block edge

#ifdef MGR_SURFACES
// Surfaces (nodes/compositor/surfaces.h): the opaque ones end the ray at their depth and lie
// behind it; the translucent ones, depth-peeled nearest first, are composited where the ray
// passes them, with the volume's samples between them.
uniform sampler2D u_opaque_color;   // premultiplied
uniform sampler2D u_opaque_depth;   // window depth, 1: none
uniform sampler2D u_peel_color[MGR_SURFACES];
uniform sampler2D u_peel_depth[MGR_SURFACES];
uniform int u_peels;                // peels drawn (0 when every surface is opaque)
#endif

in vec2 v_ndc;
layout(location = 0) out vec4 o_color;

// Slab test against the unit cube in texture space; t is in world mm along `dir`.
vec2 boxInterval(vec3 origin, vec3 dir)
{
    vec3 o = (u_box_world_to_tex * vec4(origin, 1.0)).xyz;
    vec3 d = (u_box_world_to_tex * vec4(dir, 0.0)).xyz;
    vec3 inv = 1.0 / d;
    vec3 a = (vec3(0.0) - o) * inv, b = (vec3(1.0) - o) * inv;
    vec3 lo = min(a, b), hi = max(a, b);
    return vec2(max(max(lo.x, lo.y), lo.z), min(min(hi.x, hi.y), hi.z));
}

// A deterministic per-pixel offset in [0, 1): no wood grain, and the same image every run.
float jitter(uvec2 pixel)
{
    uint h = pixel.x * 1973u + pixel.y * 9277u + u_seed * 26699u;
    h = (h ^ (h >> 13u)) * 1274126177u;
    return float(h & 0xffffu) / 65536.0;
}

// Empty-space skipping walks the brick grid alongside the ray: brick coordinates are linear
// in t (b = brickOrigin + t * brickDir), and the occupancy grid is read only when the ray
// enters another brick. From an empty brick the ray jumps to the brick's exit, on the lattice
// of sample positions so that skipping changes no sample.
float exitDistance(vec3 b, vec3 d)
{
    vec3 next = mix(floor(b), floor(b) + 1.0, greaterThan(d, vec3(0.0)));
    vec3 tt = mix((next - b) / d, vec3(1e30), equal(d, vec3(0.0)));
    return max(min(min(tt.x, tt.y), tt.z), 0.0);
}

#ifdef MGR_REGIONS
// The boxes (world mm) of the fragments called only where a ray crosses them (shader.rules'
// regions; FragmentDef::outside): the ray marches past them with the lean code, where those
// fragments' outside values pass through, and through them with the full code.
uniform int u_regions;
uniform vec3 u_region_lo[MGR_REGIONS];
uniform vec3 u_region_hi[MGR_REGIONS];

// The stretch of the ray from the first box it enters to the last it leaves; empty (x > y)
// when it misses them all.
vec2 regionInterval(vec3 origin, vec3 dir)
{
    vec2 span = vec2(1e30, -1e30);
    vec3 inv = 1.0 / dir;
    for (int k = 0; k < u_regions; ++k) {
        vec3 a = (u_region_lo[k] - origin) * inv, b = (u_region_hi[k] - origin) * inv;
        vec3 lo = min(a, b), hi = max(a, b);
        float enter = max(max(lo.x, lo.y), lo.z), leave = min(min(hi.x, hi.y), hi.z);
        if (enter <= leave) span = vec2(min(span.x, enter), max(span.y, leave));
    }
    return span;
}
#endif

#ifdef MGR_SURFACES
// The distance along the ray of the surface point at this pixel's window depth z.
float surfaceDistance(float z, vec3 origin, vec3 dir)
{
    vec4 p = u_inverse_view_projection * vec4(v_ndc, 2.0 * z - 1.0, 1.0);
    return dot(p.xyz / p.w - origin, dir);
}
#endif

// The ray's state, shared by main() and the marches along it.
vec3 origin, dir;
float t;                  // the next sample's distance along the ray, mm
int steps;                // samples taken or skipped so far
float tCut;               // where the ray entered the volume behind any clip
vec3 cutNormal;           // the clip's cut face normal there
vec4 ray_accumulated;
float hitDistance;        // where the ray became half opaque; -1: not yet
vec3 brickOrigin, brickDir;
ivec3 lastBrick;
bool occupied;
#ifdef MGR_IMPORTANCE
MgrImportanceRay importanceRay;
#endif
#ifdef MGR_SURFACES
float layerT[MGR_SURFACES];
vec4 layerColor[MGR_SURFACES];
int layers;
int nextLayer;
#endif

// Samples from t on while t < tTo, front to back. ray_in_regions is a constant at each call:
// the compiler keeps only the code for it. Early termination sets t past every end.
void march(const bool ray_in_regions, float tTo)
{
    for (; steps < u_max_steps && t < tTo; ++steps, t += u_step) {
#ifdef MGR_SURFACES
        // Layers the ray has passed since the last sample, in depth order.
        for (; nextLayer < layers && layerT[nextLayer] <= t; ++nextLayer) {
            ray_accumulated += (1.0 - ray_accumulated.a) * layerColor[nextLayer];
            if (hitDistance < 0.0 && ray_accumulated.a >= 0.5) hitDistance = layerT[nextLayer];
        }
#endif
        if (u_skip_empty != 0) {
            vec3 b = brickOrigin + t * brickDir;
            ivec3 brick = clamp(ivec3(floor(b)), ivec3(0), ivec3(u_bricks) - 1);
            if (brick != lastBrick) {
                lastBrick = brick;
                occupied = texelFetch(u_occupancy, brick, 0).r > 0.0;
            }
            if (!occupied) {
                // A whole empty block is crossed at once, else this brick. The jump ends on the
                // last lattice point inside; the loop's step then leaves.
                vec3 c = b / u_coarse_factor;
                ivec3 block = clamp(ivec3(floor(c)), ivec3(0), ivec3(u_coarse_blocks) - 1);
                bool blockEmpty = texelFetch(u_coarse, block, 0).r == 0.0;
                float exitT = blockEmpty ? exitDistance(c, brickDir / u_coarse_factor) : exitDistance(b, brickDir);
                t += max(floor((exitT - 1e-4) / u_step), 0.0) * u_step;
                continue;
            }
        }
        vec3 ray_position = origin + t * dir;
#ifdef MGR_IMPORTANCE
        // Inside an important shape's importance shadow (docs/importance.md): not drawn.
        float kept = mgr_importance_kept_along(importanceRay, t);
        if (kept <= 0.0) continue;
        float lit = mgr_light_factor(ray_position);
#endif
        vec3 ray_unwarped = ray_position;
        float ray_time = u_time;
        vec3 ray_direction = dir;
        float ray_step = u_step;
        vec3 ray_eye = u_eye;
        float ray_distance = length(ray_position - u_eye);
        vec3 ray_cut_normal = t - tCut < u_cap_depth ? cutNormal : vec3(0.0);
        vec4 ray_color = vec4(0.0);
#pragma mgr_stage(warp)
#pragma mgr_stage(fetch)
#pragma mgr_stage(classify)
#pragma mgr_stage(shade)
#ifdef MGR_IMPORTANCE
        ray_color.a *= kept;
        ray_color.rgb *= lit;
#endif
#ifndef MGR_SINK_accumulated
        // Opacity correction: ray_color.a is the opacity of u_unit mm of material.
        float alpha = ray_color.a > 0.0 ? 1.0 - pow(1.0 - min(ray_color.a, 1.0), u_step / u_unit) : 0.0;
        ray_accumulated += (1.0 - ray_accumulated.a) * vec4(ray_color.rgb * alpha, alpha);
#endif
#pragma mgr_stage(composite)
        if (hitDistance < 0.0 && ray_accumulated.a >= 0.5) hitDistance = t;
        if (ray_accumulated.a >= u_termination) {  // early ray termination
            t = 1e30;
            break;
        }
    }
}

void main()
{
    vec4 nearPoint = u_inverse_view_projection * vec4(v_ndc, -1.0, 1.0);
    vec4 farPoint = u_inverse_view_projection * vec4(v_ndc, 1.0, 1.0);
    origin = nearPoint.xyz / nearPoint.w;
    dir = normalize(farPoint.xyz / farPoint.w - origin);
    vec2 interval = boxInterval(origin, dir);
    float tStart = max(interval.x, 0.0);  // the camera may be inside the volume
    float tEnd = interval.y;
    mgr_clip_interval(origin, dir, tStart, tEnd, cutNormal);
    tCut = tStart;
    ray_accumulated = vec4(0.0);
    hitDistance = -1.0;
#ifdef MGR_SURFACES
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    float opaqueZ = texelFetch(u_opaque_depth, pixel, 0).r;
    float opaqueT = opaqueZ < 1.0 ? surfaceDistance(opaqueZ, origin, dir) : 1e30;
    // Samples end half a step before an opaque surface: a sample stands for the step behind
    // it, and a surface on a cut face (a cut plane) would otherwise show speckles of volume.
    tEnd = min(tEnd, opaqueT - 0.5 * u_step);
    layers = 0;
    nextLayer = 0;
    for (int k = 0; k < MGR_SURFACES; ++k) {
        if (k >= u_peels) break;
        float z = texelFetch(u_peel_depth[k], pixel, 0).r;
        if (z >= 1.0) break;  // no nearer layer left: none farther either
        layerT[layers] = surfaceDistance(z, origin, dir);
        layerColor[layers] = texelFetch(u_peel_color[k], pixel, 0);
        ++layers;
    }
#endif
    t = tStart + jitter(uvec2(gl_FragCoord.xy)) * u_jitter * u_step;
    steps = 0;
#ifdef MGR_IMPORTANCE
    // The culled stretch a ray starts in (the camera inside an importance shadow, as it is on
    // its axis) is crossed testing importance alone; later culled samples are skipped one by one.
    importanceRay = mgr_importance_ray(origin, dir);
    for (int i = 0; i < u_max_steps && t < tEnd && mgr_importance_kept_along(importanceRay, t) <= 0.0; ++i) t += u_step;
#endif
    brickOrigin = (u_box_world_to_tex * vec4(origin, 1.0)).xyz * u_brick_scale;
    brickDir = (u_box_world_to_tex * vec4(dir, 0.0)).xyz * u_brick_scale;
    lastBrick = ivec3(-1);
    occupied = true;
#ifdef MGR_REGIONS
    // Lean before the regions, full through them, lean after: the same samples as one march.
    vec2 regions = regionInterval(origin, dir);
#ifdef MGR_REGION_CAPS
    // And the cap behind a cut face, where ray_cut_normal is not 0 (a step more: rounding).
    if (dot(cutNormal, cutNormal) > 0.0) regions = vec2(min(regions.x, tCut), max(regions.y, tCut + u_cap_depth + u_step));
#endif
    if (regions.x > regions.y) regions = vec2(1e30);  // no region on this ray: lean all along
    march(false, min(regions.x, tEnd));
    march(true, min(regions.y, tEnd));
    march(false, tEnd);
#else
    march(true, tEnd);
#endif
#ifdef MGR_SURFACES
    // Layers past the volume's last sample, then the opaque surface.
    for (; nextLayer < layers; ++nextLayer) {
        ray_accumulated += (1.0 - ray_accumulated.a) * layerColor[nextLayer];
        if (hitDistance < 0.0 && ray_accumulated.a >= 0.5) hitDistance = layerT[nextLayer];
    }
    if (opaqueZ < 1.0) {
        ray_accumulated += (1.0 - ray_accumulated.a) * texelFetch(u_opaque_color, pixel, 0);
        if (hitDistance < 0.0) hitDistance = opaqueT;
    }
#endif
    o_color = ray_accumulated + (1.0 - ray_accumulated.a) * vec4(u_background.rgb * u_background.a, u_background.a);
    // Depth where the ray became half opaque, so surfaces can be mixed in later.
    if (hitDistance < 0.0) {
        gl_FragDepth = 1.0;
    } else {
        vec4 clip = u_view_projection * vec4(origin + hitDistance * dir, 1.0);
        gl_FragDepth = clamp(0.5 * clip.z / clip.w + 0.5, 0.0, 1.0);
    }
}
