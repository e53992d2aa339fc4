/*--- mgr-compositor
name: slices
doc: >
  The seed's reference DVR: textured planes drawn back to front and blended "over" by the GL
  (seed L1965-2184). Each fragment of a plane is one sample, classified and shaded by the same
  fragments as the ray caster; opacity is corrected for the distance between planes along the
  ray. No composite stage (the blending is the composite) and no depth.
builtins: ray_builtins  # shaders/compositors/ray_builtins.yaml
nodes: [compositor.slices]
sinks:
  position: {type: vec3, after: warp, doc: "A warp fragment output (vec3): where each sample is really taken."}
  color: {type: vec4, after: shade, doc: "The fragment output (vec4) that is each sample's colour and opacity."}
needs: [color]  # at least one of them
---*/
#version 450 core
#pragma mgr_declarations

uniform vec3 u_eye;
uniform mat4 u_box_world_to_tex;
uniform vec3 u_plane_normal;   // world, unit
uniform float u_plane_spacing;  // mm between planes along their normal
uniform float u_unit;           // mm: a classify alpha is the opacity of this much material

in vec3 v_world;
layout(location = 0) out vec4 o_color;

void main()
{
    vec3 tex = (u_box_world_to_tex * vec4(v_world, 1.0)).xyz;
    if (any(lessThan(tex, vec3(0.0))) || any(greaterThan(tex, vec3(1.0)))) discard;
    vec3 ray_position = v_world;
    vec3 ray_direction = normalize(v_world - u_eye);
    // The ray crosses planes obliquely: the material between two of them is longer.
    float ray_step = u_plane_spacing / max(abs(dot(ray_direction, u_plane_normal)), 1e-3);
    vec3 ray_eye = u_eye;
    float ray_distance = length(v_world - u_eye);
    vec4 ray_accumulated = vec4(0.0);
    vec4 ray_color = vec4(0.0);
#pragma mgr_stage(warp)
#pragma mgr_stage(fetch)
#pragma mgr_stage(classify)
#pragma mgr_stage(shade)
    float alpha = 1.0 - pow(1.0 - clamp(ray_color.a, 0.0, 1.0), ray_step / u_unit);
    o_color = vec4(ray_color.rgb * alpha, alpha);  // premultiplied: blended ONE, ONE_MINUS_SRC_ALPHA
}
