/*--- mgr-compositor
name: surface
doc: >
  One surface layer's pixels: a mesh drawn with depth testing, each pixel coloured by the
  fragments its `color` sink reaches (attributes, then shade, then composite) and made
  translucent by the layer's opacity. Depth peeling: with u_peel set, a pixel at or in front of
  the previous peel's depth is discarded, so the k-th pass keeps the k-th nearest surface; and a
  pixel behind the opaque surfaces' depth is discarded.
builtins: surface_builtins  # shaders/compositors/surface_builtins.yaml
nodes: [shader.surface]
requires: [clip, layer, importance]  # shaders/lib: the compositor's clips; peeling and opacity; importance culling
sinks:
  color: {type: vec4, after: composite, doc: "The surface fragment output (vec4) that is each pixel's colour and opacity, not premultiplied."}
needs: [color]
---*/
#version 450 core
#pragma mgr_declarations

uniform float u_time;  // FrameRequest.time, [0, 1]

uniform vec3 u_eye;
uniform int u_cap_closed;         // a closed mesh: what is seen of its inside through a cut is capped
uniform mat4 u_view_projection;

in vec3 v_position;
in vec3 v_normal;
in vec3 v_uvt;
in vec3 v_split;
in vec3 v_medial;
layout(location = 0) out vec4 o_color;

void main()
{
    if (mgr_clipped(v_position)) discard;
    // Inside the importance shadow of a shape of a lower rank (docs/importance.md): culled.
    float kept = mgr_importance_kept(v_position);
    if (kept <= 0.0) discard;
    vec3 ray_position = v_position;
    vec3 ray_eye = u_eye;
    float ray_time = u_time;
    vec3 ray_direction = normalize(v_position - u_eye);
    float ray_distance = length(v_position - u_eye);
    float n = length(v_normal);
    vec3 outward = n > 0.0 ? v_normal / n : -ray_direction;
    float ray_facing = dot(outward, ray_direction) <= 0.0 ? 1.0 : -1.0;
    vec3 ray_normal = ray_facing * outward;
    float depth = gl_FragCoord.z;
    // A closed surface's inside is seen only through a cut: there the cut face is its cap, at
    // the cut's depth, lit by the cut's normal, as a solid would be.
    if (u_cap_closed != 0 && ray_facing < 0.0) {
        float t0 = 0.0, t1 = 1e30;
        vec3 cut;
        mgr_clip_interval(u_eye, ray_direction, t0, t1, cut);
        if (dot(cut, cut) > 0.0 && t0 < ray_distance) {
            ray_position = u_eye + t0 * ray_direction;
            ray_distance = t0;
            ray_normal = cut;
            ray_facing = 1.0;
            vec4 clip = u_view_projection * vec4(ray_position, 1.0);
            depth = clamp(0.5 * clip.z / clip.w + 0.5, 0.0, 1.0);
        }
    }
    gl_FragDepth = depth;
    if (mgr_layer_hidden(depth)) discard;
    vec3 ray_uvt = v_uvt;
    vec3 ray_split = v_split;
    vec3 ray_medial = v_medial;
    vec2 ray_pixel = gl_FragCoord.xy;
    vec4 ray_color = vec4(1.0);
#pragma mgr_stage(attributes)
#pragma mgr_stage(shade)
#pragma mgr_stage(composite)
    o_color = mgr_layer_color(ray_color) * kept;
    o_color.rgb *= mgr_light_factor(ray_position);
    if (o_color.a <= 0.0) discard;
}
