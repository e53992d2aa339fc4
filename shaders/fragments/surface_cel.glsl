/*--- mgr-fragment
name: surface_cel
doc: "Cel (toon) shading: the headlight's diffuse term cut into `bands` flat steps between `dark` and 1."
stage: shade
inputs:
  color: {type: vec4}
  normal: {type: vec3, builtin: normal}
  direction: {type: vec3, builtin: direction}
params:
  bands: {type: int, default: 3, min: 1, max: 16, ui: slider}
  dark: {type: float, default: 0.35, min: 0.0, max: 1.0, ui: slider, doc: "The darkest band's brightness."}
outputs:
  shaded: {type: vec4}
---*/
void mgr_surface_cel(vec4 color, vec3 normal, vec3 direction, int bands, float dark, out vec4 shaded)
{
    float d = max(dot(normal, -direction), 0.0);
    float n = float(max(bands, 1));
    float band = min(floor(d * n), n - 1.0) / max(n - 1.0, 1.0);  // 0 .. 1 in n steps
    shaded = vec4(color.rgb * mix(dark, 1.0, n > 1.0 ? band : 1.0), color.a);
}
