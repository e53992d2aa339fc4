/*--- mgr-fragment
name: levoy
doc: "Gradient-magnitude opacity (seed Program 3, after Levoy 1990): boundaries stay, homogeneous regions fade."
stage: classify
inputs:
  color: {type: vec4}
  gradient: {type: vec3}
params:
  scale: {type: float, default: 100.0, min: 0.001, doc: "Gradient magnitude (data units per mm) that keeps the full opacity."}
outputs:
  modulated: {type: vec4}
---*/
void mgr_levoy(vec4 color, vec3 gradient, float scale, out vec4 modulated)
{
    modulated = vec4(color.rgb, color.a * clamp(length(gradient) / scale, 0.0, 1.0));
}
