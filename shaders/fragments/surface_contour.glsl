/*--- mgr-fragment
name: surface_contour
doc: "Silhouette and contour lines: where the surface turns away from the viewer (n . v near 0), a line `width` pixels wide in `line` colour over the shaded colour; the width is measured in screen space from the derivative of n . v, so it stays the same at any zoom. With `threshold` above 0 the line is instead where |n . v| is below it, as the seed's contour shader discards the rest (Program 19; an important shape's outline drawn through occluders with shader.surface's on_top). `fill` 0 keeps only the lines."
stage: composite
inputs:
  color: {type: vec4}
  normal: {type: vec3, builtin: normal}
  direction: {type: vec3, builtin: direction}
params:
  width: {type: float, default: 2.0, min: 0.1, max: 20.0, ui: slider, doc: "Line width in pixels."}
  line: {type: color4, default: [0.0, 0.0, 0.0, 1.0], ui: color}
  fill: {type: float, default: 1.0, min: 0.0, max: 1.0, ui: slider, doc: "Opacity of the surface between the lines."}
  threshold: {type: float, default: 0.0, min: 0.0, max: 1.0, ui: slider, doc: "Above 0: the line is where |n . v| < threshold (an angle band, wider where the surface curves slowly), not `width` pixels."}
outputs:
  outlined: {type: vec4}
---*/
void mgr_surface_contour(vec4 color, vec3 normal, vec3 direction, float width, vec4 line, float fill, float threshold, out vec4 outlined)
{
    float facing = abs(dot(normal, direction));  // 0 on the silhouette
    float perPixel = max(fwidth(facing), 1e-4);
    float edge = threshold > 0.0 ? (facing < threshold ? 1.0 : 0.0) : 1.0 - smoothstep(width - 0.5, width + 0.5, facing / perPixel);
    vec4 base = vec4(color.rgb, color.a * fill);
    outlined = mix(base, line, edge * line.a);
    outlined.a = max(outlined.a, edge * line.a);
}
