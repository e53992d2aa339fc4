#version 450 core
// The surfaces' merge: the depth-peeled layers (nearest first) over the opaque surfaces over
// the background, front to back. Depth: where the layers first reach half opacity.
// compositor.surface merges every pixel; compositor.slices only the pixels whose ray misses
// the volume's box (its planes merge the rest), u_only_outside_box.
#define MGR_MAX_PEELS 8  // 18 samplers: within every GL 4.5 driver's 32
uniform sampler2D u_peel_color[MGR_MAX_PEELS];
uniform sampler2D u_peel_depth[MGR_MAX_PEELS];
uniform int u_peels;
uniform sampler2D u_opaque_color;
uniform sampler2D u_opaque_depth;
uniform vec4 u_background;
uniform int u_only_outside_box;
uniform mat4 u_inverse_view_projection;
uniform mat4 u_box_world_to_tex;

in vec2 v_ndc;
layout(location = 0) out vec4 o_color;

// Whether this pixel's ray crosses the unit texture cube (a slab test in texture space).
bool rayMeetsBox()
{
    vec4 nearPoint = u_inverse_view_projection * vec4(v_ndc, -1.0, 1.0);
    vec4 farPoint = u_inverse_view_projection * vec4(v_ndc, 1.0, 1.0);
    vec3 o = (u_box_world_to_tex * vec4(nearPoint.xyz / nearPoint.w, 1.0)).xyz;
    vec3 d = (u_box_world_to_tex * vec4(farPoint.xyz / farPoint.w - nearPoint.xyz / nearPoint.w, 0.0)).xyz;
    vec3 inv = 1.0 / d;
    vec3 a = -o * inv, b = (vec3(1.0) - o) * inv;
    vec3 lo = min(a, b), hi = max(a, b);
    float enter = max(max(lo.x, lo.y), lo.z), leave = min(min(hi.x, hi.y), hi.z);
    return leave >= max(enter, 0.0);
}

void main()
{
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    if (u_only_outside_box != 0 && rayMeetsBox()) {
        o_color = vec4(0.0);
        gl_FragDepth = 1.0;
        return;
    }
    vec4 sum = vec4(0.0);
    float depth = 1.0;
    for (int k = 0; k < MGR_MAX_PEELS; ++k) {
        if (k >= u_peels) break;
        float z = texelFetch(u_peel_depth[k], pixel, 0).r;
        if (z >= 1.0) break;  // no nearer layer left: none farther either
        sum += (1.0 - sum.a) * texelFetch(u_peel_color[k], pixel, 0);
        if (depth >= 1.0 && sum.a >= 0.5) depth = z;
    }
    float opaque = texelFetch(u_opaque_depth, pixel, 0).r;
    if (opaque < 1.0) {
        sum += (1.0 - sum.a) * texelFetch(u_opaque_color, pixel, 0);
        if (depth >= 1.0) depth = opaque;
    }
    o_color = sum + (1.0 - sum.a) * vec4(u_background.rgb * u_background.a, u_background.a);
    gl_FragDepth = depth;
}
