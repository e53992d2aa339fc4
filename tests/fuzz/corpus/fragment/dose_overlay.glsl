/*--- mgr-fragment
name: dose_overlay
doc: "Tints a sample toward a dose colour above a threshold, and makes that dose visible: the seed's red dose cloud (Fig. 13)."
stage: classify
inputs:
  color: {type: vec4, doc: "The anatomy's colour and opacity."}
  dose: {type: float, doc: "Gy, e.g. a sample of a dose grid."}
params:
  threshold: {type: float, default: 50.0, min: 0.0, doc: "Gy where the tint starts."}
  maximum: {type: float, default: 78.0, min: 0.0, doc: "Gy of full tint."}
  tint: {type: color3, default: [1.0, 0.1, 0.05], ui: color}
  opacity: {type: float, default: 0.05, min: 0.0, max: 1.0, ui: slider, doc: "Opacity per unit length of the dose cloud at its maximum."}
outputs:
  tinted: {type: vec4}
---*/
void mgr_dose_overlay(vec4 color, float dose, float threshold, float maximum, vec3 tint, float opacity, out vec4 tinted)
{
    float w = clamp((dose - threshold) / max(maximum - threshold, 1e-3), 0.0, 1.0);
    tinted = vec4(mix(color.rgb, tint, w), max(color.a, w * opacity));
}
