// What every surface layer's pixel shares (nodes/compositor/surfaces.h): depth peeling (with
// u_peel set, a pixel at or in front of the previous peel's depth is another peel's), the
// opaque surfaces' depth (a translucent pixel behind it is hidden), and the layer's opacity.
uniform float u_opacity;          // the layer's: multiplies the colour's alpha
uniform int u_peel;               // 1: keep only what lies behind u_peel_depth
uniform sampler2D u_peel_depth;   // the previous peel's window depth
uniform int u_behind_opaque;      // 1: discard what lies behind u_opaque_depth
uniform sampler2D u_opaque_depth; // the opaque surfaces' window depth

// Whether a pixel at window depth `depth` belongs to another pass.
bool mgr_layer_hidden(float depth)
{
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    if (u_peel != 0 && depth <= texelFetch(u_peel_depth, pixel, 0).r) return true;
    return u_behind_opaque != 0 && depth >= texelFetch(u_opaque_depth, pixel, 0).r;
}

// The layer's premultiplied colour: the fragments' colour (not premultiplied) times its opacity.
vec4 mgr_layer_color(vec4 color)
{
    float alpha = clamp(color.a * u_opacity, 0.0, 1.0);
    return vec4(clamp(color.rgb, 0.0, 1.0) * alpha, alpha);
}
