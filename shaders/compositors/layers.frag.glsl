#version 450 core
// compositor.surface's merge: the depth-peeled layers (nearest first) over the opaque surfaces
// over the background, front to back. Depth: where the layers first reach half opacity.
#define MGR_MAX_PEELS 8  // 18 samplers: within every GL 4.5 driver's 32
uniform sampler2D u_peel_color[MGR_MAX_PEELS];
uniform sampler2D u_peel_depth[MGR_MAX_PEELS];
uniform int u_peels;
uniform sampler2D u_opaque_color;
uniform sampler2D u_opaque_depth;
uniform vec4 u_background;

layout(location = 0) out vec4 o_color;

void main()
{
    ivec2 pixel = ivec2(gl_FragCoord.xy);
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
