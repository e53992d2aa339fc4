/*--- mgr-compositor
name: slices
doc: >
  The seed's reference DVR: textured planes drawn back to front and blended "over" by the GL
  (seed L1965-2184). Each fragment of a plane is one sample, classified and shaded by the same
  fragments as the ray caster; opacity is corrected for the distance between planes along the
  ray. No composite stage (the blending is the composite) and no depth.
builtins: ray_builtins  # shaders/compositors/ray_builtins.yaml
nodes: [compositor.slices]
requires: [clip, importance]  # shaders/lib: the compositor's planes and crop box; importance culling
sinks:
  position: {type: vec3, after: warp, doc: "A warp fragment output (vec3): where each sample is really taken."}
  color: {type: vec4, after: shade, doc: "The fragment output (vec4) that is each sample's colour and opacity."}
needs: [color]  # at least one of them
---*/
#version 450 core
#pragma mgr_declarations

uniform float u_time;  // FrameRequest.time, [0, 1]

uniform vec3 u_eye;
uniform mat4 u_box_world_to_tex;
uniform vec3 u_plane_normal;   // world, unit
uniform float u_plane_spacing;  // mm between planes along their normal
uniform float u_unit;           // mm: a classify alpha is the opacity of this much material

in vec3 v_world;
layout(location = 0) out vec4 o_color;

bool outsideBox(vec3 world)
{
    vec3 tex = (u_box_world_to_tex * vec4(world, 1.0)).xyz;
    return any(lessThan(tex, vec3(0.0))) || any(greaterThan(tex, vec3(1.0)));
}

#ifdef MGR_SURFACES
// Surfaces (nodes/compositor/surfaces.h), merged plane by plane: each plane's sample lies over
// the layers between it and the next plane behind; the farthest plane takes every layer behind
// it and the opaque surface, the nearest every layer in front of it. Where the ray misses the
// box, compositor.slices merges the layers in a full-screen pass instead.
uniform mat4 u_inverse_view_projection;
uniform vec2 u_viewport;
uniform sampler2D u_opaque_color;
uniform sampler2D u_opaque_depth;
uniform sampler2D u_peel_color[MGR_SURFACES];
uniform sampler2D u_peel_depth[MGR_SURFACES];
uniform int u_peels;

vec3 g_origin, g_dir;  // this pixel's ray: from the near plane, unit direction

float surfaceDistance(float z)
{
    vec2 ndc = gl_FragCoord.xy / u_viewport * 2.0 - 1.0;
    vec4 p = u_inverse_view_projection * vec4(ndc, 2.0 * z - 1.0, 1.0);
    return dot(p.xyz / p.w - g_origin, g_dir);
}

// The layers with distance in (from, to], front to back, then the opaque surface if it is there.
vec4 layersBetween(float from, float to)
{
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec4 sum = vec4(0.0);
    for (int k = 0; k < MGR_SURFACES; ++k) {
        if (k >= u_peels) break;
        float z = texelFetch(u_peel_depth[k], pixel, 0).r;
        if (z >= 1.0) break;
        float t = surfaceDistance(z);
        if (t > from && t <= to) sum += (1.0 - sum.a) * texelFetch(u_peel_color[k], pixel, 0);
    }
    float opaqueZ = texelFetch(u_opaque_depth, pixel, 0).r;
    if (opaqueZ < 1.0) {
        float t = surfaceDistance(opaqueZ);
        if (t > from && t <= to) sum += (1.0 - sum.a) * texelFetch(u_opaque_color, pixel, 0);
    }
    return sum;
}
#endif

void main()
{
    if (outsideBox(v_world) || mgr_clipped(v_world)) discard;
    vec3 ray_position = v_world;
    vec3 ray_unwarped = ray_position;
    float ray_time = u_time;
    vec3 ray_direction = normalize(v_world - u_eye);
    // The ray crosses planes obliquely: the material between two of them is longer.
    float ray_step = u_plane_spacing / max(abs(dot(ray_direction, u_plane_normal)), 1e-3);
#ifdef MGR_SURFACES
    vec2 ndc = gl_FragCoord.xy / u_viewport * 2.0 - 1.0;
    vec4 nearPoint = u_inverse_view_projection * vec4(ndc, -1.0, 1.0);
    g_origin = nearPoint.xyz / nearPoint.w;
    g_dir = ray_direction;
    float here = dot(v_world - g_origin, g_dir);
    bool nearest = outsideBox(v_world - ray_step * ray_direction);
    bool farthest = outsideBox(v_world + ray_step * ray_direction);
    float opaqueZ = texelFetch(u_opaque_depth, ivec2(gl_FragCoord.xy), 0).r;
    if (opaqueZ < 1.0 && surfaceDistance(opaqueZ) < here) {
        // Behind the opaque surface: only the nearest plane draws, what lies in front of it.
        if (!nearest) discard;
        o_color = layersBetween(-1e30, 1e30);
        return;
    }
#endif
    vec3 ray_eye = u_eye;
    float ray_distance = length(v_world - u_eye);
    vec3 ray_cut_normal = mgr_cut_normal_near(v_world, ray_direction, u_cap_depth);
    vec4 ray_accumulated = vec4(0.0);
    vec4 ray_color = vec4(0.0);
#pragma mgr_stage(warp)
#pragma mgr_stage(fetch)
#pragma mgr_stage(classify)
#pragma mgr_stage(shade)
#ifdef MGR_IMPORTANCE
    // Inside an important shape's importance shadow (docs/importance.md): not drawn. The
    // seed's Program 17 stencils each plane; here each plane's fragment asks the same question.
    ray_color.a *= mgr_importance_kept(v_world);
    ray_color.rgb *= mgr_light_factor(v_world);
#endif
    float alpha = 1.0 - pow(1.0 - clamp(ray_color.a, 0.0, 1.0), ray_step / u_unit);
    o_color = vec4(ray_color.rgb * alpha, alpha);  // premultiplied: blended ONE, ONE_MINUS_SRC_ALPHA
#ifdef MGR_SURFACES
    o_color += (1.0 - o_color.a) * layersBetween(here, farthest ? 1e30 : here + ray_step);
    if (nearest) {
        vec4 front = layersBetween(-1e30, here);
        o_color = front + (1.0 - front.a) * o_color;
    }
#endif
}
