/*--- mgr-compositor
name: slice_view
doc: >
  A 2D slice view: every pixel is one world point on a plane (u_origin + x u_right + y u_up, in
  mm), coloured by the same ray-sample fragments a ray caster uses (warp, fetch, classify,
  shade) and laid over the background by its alpha. No camera, no depth.
builtins: ray_builtins  # shaders/compositors/ray_builtins.yaml
nodes: [compositor.slice_view]
requires: [clip]
sinks:
  position: {type: vec3, after: warp, doc: "A warp fragment output (vec3): where each pixel is really sampled."}
  color: {type: vec4, after: shade, doc: "The fragment output (vec4) that is each pixel's colour and opacity, not premultiplied."}
needs: [color]
---*/
#version 450 core
#pragma mgr_declarations

uniform float u_time;  // FrameRequest.time, [0, 1]

uniform vec3 u_origin;      // world mm at the frame's centre
uniform vec3 u_right;       // world mm per NDC unit along x
uniform vec3 u_up;          // world mm per NDC unit along y
uniform vec3 u_normal;      // the plane's unit normal
uniform vec4 u_background;

in vec2 v_ndc;
layout(location = 0) out vec4 o_color;

void main()
{
    vec3 world = u_origin + v_ndc.x * u_right + v_ndc.y * u_up;
    vec4 background = vec4(u_background.rgb * u_background.a, u_background.a);
    if (mgr_clipped(world)) {
        o_color = background;
        return;
    }
    vec3 ray_position = world;
    vec3 ray_unwarped = ray_position;
    float ray_time = u_time;
    vec3 ray_direction = -u_normal;  // looking at the plane along its normal
    float ray_step = 1.0;
    vec3 ray_eye = world + 1000.0 * u_normal;
    float ray_distance = 1000.0;
    vec4 ray_accumulated = vec4(0.0);
    vec3 ray_cut_normal = vec3(0.0);
    vec4 ray_color = vec4(0.0);
#pragma mgr_stage(warp)
#pragma mgr_stage(fetch)
#pragma mgr_stage(classify)
#pragma mgr_stage(shade)
    float alpha = clamp(ray_color.a, 0.0, 1.0);
    o_color = vec4(clamp(ray_color.rgb, 0.0, 1.0) * alpha, alpha) + (1.0 - alpha) * background;
    gl_FragDepth = 1.0;
}
