/*--- mgr-fragment
name: specularity
doc: "Camera-facing opacity (seed Program 4, after Diepstraten et al. 2003): interfaces that face the viewer become transparent, as in a volume contour shader."
stage: classify
inputs:
  color: {type: vec4}
  gradient: {type: vec3}
  direction: {type: vec3, builtin: direction}
params:
  strength: {type: float, default: 1.0, min: 0.0, max: 1.0, ui: slider, doc: "1: a surface facing the camera is fully transparent."}
outputs:
  modulated: {type: vec4}
---*/
void mgr_specularity(vec4 color, vec3 gradient, vec3 direction, float strength, out vec4 modulated)
{
    float m = length(gradient);
    // The seed's dot(normalize(camera), gradient), two-sided: facing is facing either way.
    float facing = m > 0.0 ? abs(dot(-direction, gradient / m)) : 0.0;
    modulated = vec4(color.rgb, color.a * (1.0 - strength * facing));
}
