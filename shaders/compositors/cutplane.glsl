/*--- mgr-compositor
name: cutplane
doc: >
  A cut plane's pixels: the plane's polygon inside a volume's box, drawn like a surface layer
  (depth test, depth peeling, the compositor's clips), each pixel coloured by ray-sample
  fragments at its world position (warp, fetch, classify, shade: a CT window, label colours, the
  catalog's (u, v, t)). The fragment's alpha is the plane's own (not per mm), times the layer's
  opacity.
builtins: ray_builtins  # shaders/compositors/ray_builtins.yaml
nodes: [shader.plane]
requires: [clip, layer]  # shaders/lib: the compositor's clips; peeling and opacity
sinks:
  position: {type: vec3, after: warp, doc: "A warp fragment output (vec3): where each pixel is really sampled."}
  color: {type: vec4, after: shade, doc: "The fragment output (vec4) that is each pixel's colour and opacity, not premultiplied."}
needs: [color]
---*/
#version 450 core
#pragma mgr_declarations

uniform float u_time;  // FrameRequest.time, [0, 1]

uniform vec3 u_eye;

in vec3 v_position;
in vec3 v_normal;
in vec3 v_uvt;
in vec3 v_medial;
layout(location = 0) out vec4 o_color;

void main()
{
    if (mgr_layer_hidden(gl_FragCoord.z)) discard;
    if (mgr_clipped(v_position)) discard;
    vec3 ray_position = v_position;
    vec3 ray_unwarped = ray_position;
    float ray_time = u_time;
    vec3 ray_direction = normalize(v_position - u_eye);
    float ray_step = 1.0;
    vec3 ray_eye = u_eye;
    float ray_distance = length(v_position - u_eye);
    vec4 ray_accumulated = vec4(0.0);
    // The plane is a cut face: its normal, toward the viewer, lights it as a cap is lit.
    vec3 plane_normal = length(v_normal) > 0.0 ? normalize(v_normal) : -ray_direction;
    vec3 ray_cut_normal = dot(plane_normal, ray_direction) > 0.0 ? -plane_normal : plane_normal;
    vec4 ray_color = vec4(0.0);
#pragma mgr_stage(warp)
#pragma mgr_stage(fetch)
#pragma mgr_stage(classify)
#pragma mgr_stage(shade)
    o_color = mgr_layer_color(ray_color);
    if (o_color.a <= 0.0) discard;
}
