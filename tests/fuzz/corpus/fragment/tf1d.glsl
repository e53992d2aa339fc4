/*--- mgr-fragment
name: tf1d
doc: A 1D transfer function; alpha is the opacity of one unit length (compositor `unit`) of material.
stage: classify
inputs:
  value: {type: float, doc: "Data units, the domain the transfer function was made over."}
  lut: {type: image2d, doc: "A transfer.function node's table."}
params:
  opacity: {type: float, default: 1.0, min: 0.0, max: 10.0, ui: slider, doc: "Scales every alpha."}
outputs:
  color: {type: vec4}
---*/
void mgr_tf1d(float value, sampler2D lut, MgrImage lut_info, float opacity, out vec4 color)
{
    float u = clamp((value - lut_info.domain.x) / (lut_info.domain.y - lut_info.domain.x), 0.0, 1.0);
    // Texel centres: the first and last texels hold the end points exactly.
    float x = (u * (lut_info.size.x - 1.0) + 0.5) / lut_info.size.x;
    color = textureLod(lut, vec2(x, 0.5), 0.0);
    color.a = clamp(color.a * opacity, 0.0, 1.0);
}
