/*--- mgr-fragment
name: isodose
doc: "Isodose lines over a colour, as a planning system draws them on a slice (in 3D: shells of that thickness): where the dose lies within `width` mm of a level, estimated from its gradient (distance = |dose - level| / |grad dose|), that level's colour lies over the colour. Up to four levels, Gy; a level of 0 is unused."
stage: classify
requires: [volume]
inputs:
  color: {type: vec4, doc: "The anatomy's colour and opacity."}
  dose: {type: volume, doc: "The dose grid, Gy (world-fixed: wire an unwarped position when the anatomy moves)."}
  position: {type: vec3, builtin: position}
params:
  levels: {type: vec4, default: [20.0, 50.0, 70.0, 74.0], min: 0.0, doc: "Gy; 0: unused."}
  width: {type: float, default: 1.0, min: 0.05, max: 20.0, ui: slider, doc: "mm on each side of a level that is line."}
  color1: {type: color3, default: [0.2, 0.4, 1.0], ui: color}
  color2: {type: color3, default: [0.1, 0.85, 0.3], ui: color}
  color3: {type: color3, default: [1.0, 0.85, 0.1], ui: color}
  color4: {type: color3, default: [1.0, 0.15, 0.1], ui: color}
  opacity: {type: float, default: 1.0, min: 0.0, max: 1.0, ui: slider, doc: "The lines' opacity (per unit length in a ray caster)."}
outputs:
  lined: {type: vec4}
  line: {type: float, doc: "The level index drawn here, 1 to 4; 0: none."}
---*/
void mgr_isodose(vec4 color, sampler3D dose, MgrVolume dose_info, vec3 position, vec4 levels, float width, vec3 color1,
                 vec3 color2, vec3 color3, vec3 color4, float opacity, out vec4 lined, out float line)
{
    lined = color;
    line = 0.0;
    if (!mgr_volume_inside(dose_info, position)) return;
    float d = mgr_volume_value(dose, dose_info, position);
    float slope = max(length(mgr_volume_gradient(dose, dose_info, position)), 1e-6);
    vec3 colors[4] = vec3[4](color1, color2, color3, color4);
    for (int k = 0; k < 4; ++k) {
        if (levels[k] <= 0.0 || abs(d - levels[k]) / slope > width) continue;
        lined = vec4(mix(color.rgb, colors[k], opacity), max(color.a, opacity));
        line = float(k + 1);
    }
}
