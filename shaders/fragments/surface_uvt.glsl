/*--- mgr-fragment
name: surface_uvt
doc: "Object coordinates as colour on a surface that carries them, like catalog_uvt in the volume: red = u (along), green = v (around), blue = t (through)."
stage: attributes
inputs:
  uvt: {type: vec3, builtin: uvt}
params:
  alpha: {type: float, default: 1.0, min: 0.0, max: 1.0, ui: slider}
outputs:
  color: {type: vec4}
---*/
void mgr_surface_uvt(vec3 uvt, float alpha, out vec4 color)
{
    color = vec4(clamp(uvt.x, 0.0, 1.0), clamp(uvt.y, 0.0, 1.0), clamp(uvt.z, 0.0, 1.0), alpha);
}
