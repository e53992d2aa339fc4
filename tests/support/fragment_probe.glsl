/*--- mgr-compositor
name: fragment_probe
doc: Runs fragments once per draw on values from uniforms, for tests/fragments/*_test.cpp.
builtins: [ray_builtins, surface_builtins]  # both kinds of fragment run here
sinks:
  result_float: {type: float, after: composite}
  result_vec3: {type: vec3, after: composite}
  result_vec4: {type: vec4, after: composite}
---*/
#version 450 core
#pragma mgr_declarations

uniform vec3 u_position;
uniform vec3 u_direction;
uniform vec4 u_accumulated;
uniform float u_step;
uniform vec3 u_normal;
uniform float u_facing;
uniform vec3 u_uvt;
uniform vec3 u_split;
uniform vec3 u_medial;
uniform vec3 u_cut_normal;
uniform vec3 u_unwarped;
uniform float u_time;

layout(location = 0) out vec4 o_result;

void main()
{
    vec3 ray_position = u_position;
    vec3 ray_unwarped = u_unwarped;
    float ray_time = u_time;
    vec3 ray_direction = u_direction;
    float ray_step = u_step;
    vec3 ray_eye = u_position - 100.0 * u_direction;
    float ray_distance = 100.0;
    vec4 ray_accumulated = u_accumulated;
    vec3 ray_normal = u_normal;
    float ray_facing = u_facing;
    vec3 ray_uvt = u_uvt;
    vec3 ray_split = u_split;
    vec3 ray_medial = u_medial;
    vec3 ray_cut_normal = u_cut_normal;
    vec2 ray_pixel = gl_FragCoord.xy;
    float ray_result_float = 0.0;
    vec3 ray_result_vec3 = vec3(0.0);
    vec4 ray_result_vec4 = vec4(0.0);
#pragma mgr_stage(warp)
#pragma mgr_stage(fetch)
#pragma mgr_stage(attributes)
#pragma mgr_stage(classify)
#pragma mgr_stage(shade)
#pragma mgr_stage(composite)
#if defined(MGR_SINK_result_float)
    o_result = vec4(ray_result_float, 0.0, 0.0, 0.0);
#elif defined(MGR_SINK_result_vec3)
    o_result = vec4(ray_result_vec3, 0.0);
#else
    o_result = ray_result_vec4;
#endif
}
