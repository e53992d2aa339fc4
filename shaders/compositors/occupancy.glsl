/*--- mgr-compositor
name: occupancy
doc: >
  Empty-space skipping's grid, one layer of bricks per draw: one pixel per brick of the primary
  volume, holding the largest opacity the fragments give any voxel centre in it. Runs the same fragments as the ray caster
  with a fixed direction, so it is only used when opacity does not depend on the view.
builtins: ray_builtins  # shaders/compositors/ray_builtins.yaml
sinks:
  position: {type: vec3, after: warp}
  color: {type: vec4, after: shade}
  accumulated: {type: vec4, after: composite}
---*/
#version 450 core
#pragma mgr_declarations

uniform float u_time;  // FrameRequest.time, [0, 1]

uniform mat4 u_index_to_world;
uniform ivec3 u_size;    // voxels
uniform ivec3 u_bricks;  // bricks along i, j, k
uniform int u_brick;     // voxels per brick edge
uniform int u_layer;     // the brick layer (k) this draw computes

layout(location = 0) out vec4 o_occupied;

void main()
{
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    ivec3 brick = ivec3(pixel, u_layer);
    float occupied = 0.0;
    for (int k = 0; k < u_brick; ++k)
        for (int j = 0; j < u_brick; ++j)
            for (int i = 0; i < u_brick; ++i) {
                ivec3 voxel = brick * u_brick + ivec3(i, j, k);
                if (any(greaterThanEqual(voxel, u_size))) continue;
                vec3 ray_position = (u_index_to_world * vec4(vec3(voxel), 1.0)).xyz;
                vec3 ray_unwarped = ray_position;
                float ray_time = u_time;
                vec3 ray_direction = vec3(0.0, 0.0, 1.0);
                float ray_step = 1.0;
                vec3 ray_eye = ray_position - 1000.0 * ray_direction;
                float ray_distance = 0.0;
                vec3 ray_cut_normal = vec3(0.0);
                vec4 ray_accumulated = vec4(0.0);
                vec4 ray_color = vec4(0.0);
#pragma mgr_stage(warp)
#pragma mgr_stage(fetch)
#pragma mgr_stage(classify)
#pragma mgr_stage(shade)
                occupied = max(occupied, ray_color.a);
            }
    o_occupied = vec4(occupied);
}
