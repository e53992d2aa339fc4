/*--- mgr-fragment
name: surface_gooch
doc: "Gooch tone shading on a surface (seed Eqn. 5, rebuilt as the volume gooch fragment has it: I = (1 + l.n)/2 k_cool + (1 - l.n)/2 k_warm, k_cool = cool + alpha * colour, k_warm = warm + beta * colour), headlight, the mesh's normal."
stage: shade
inputs:
  color: {type: vec4}
  normal: {type: vec3, builtin: normal}
  direction: {type: vec3, builtin: direction}
params:
  cool: {type: color3, default: [0.0, 0.0, 0.55], ui: color}
  warm: {type: color3, default: [0.3, 0.3, 0.0], ui: color}
  alpha: {type: float, default: 0.25, min: 0.0, max: 1.0, ui: slider, doc: "How much of the surface's colour joins the cool tone."}
  beta: {type: float, default: 0.5, min: 0.0, max: 1.0, ui: slider, doc: "How much of it joins the warm tone."}
outputs:
  shaded: {type: vec4}
---*/
void mgr_surface_gooch(vec4 color, vec3 normal, vec3 direction, vec3 cool, vec3 warm, float alpha, float beta,
                       out vec4 shaded)
{
    float ln = dot(-direction, normal);
    vec3 kCool = cool + alpha * color.rgb;
    vec3 kWarm = warm + beta * color.rgb;
    shaded = vec4(0.5 * (1.0 + ln) * kCool + 0.5 * (1.0 - ln) * kWarm, color.a);
}
