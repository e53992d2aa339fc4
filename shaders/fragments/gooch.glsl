/*--- mgr-fragment
name: gooch
doc: "Gooch tone shading (seed Eqn. 5, rebuilt: I = (1 + l.n)/2 k_cool + (1 - l.n)/2 k_warm, as Gooch et al. 1998 print it), headlight, gradient as normal."
stage: shade
inputs:
  color: {type: vec4}
  gradient: {type: vec3}
  direction: {type: vec3, builtin: direction}
  cut_normal: {type: vec3, builtin: cut_normal, doc: "On a clip's cap, its normal: the cut face is lit as a flat face."}
params:
  cool: {type: color3, default: [0.0, 0.0, 0.55], ui: color}
  warm: {type: color3, default: [0.3, 0.3, 0.0], ui: color}
  alpha: {type: float, default: 0.25, min: 0.0, max: 1.0, ui: slider, doc: "How much of the object's colour joins the cool tone."}
  beta: {type: float, default: 0.5, min: 0.0, max: 1.0, ui: slider, doc: "How much of it joins the warm tone."}
  min_gradient: {type: float, default: 10.0, min: 0.0, doc: "Gradient magnitude below which the shading fades out."}
outputs:
  shaded: {type: vec4}
---*/
void mgr_gooch(vec4 color, vec3 gradient, vec3 direction, vec3 cut_normal, vec3 cool, vec3 warm, float alpha, float beta,
               float min_gradient, out vec4 shaded)
{
    // A cap is a flat cut face: its normal, fully shaded, whatever the gradient inside.
    bool cap = dot(cut_normal, cut_normal) > 0.0;
    float m = cap ? 1e30 : length(gradient);
    vec3 n = cap ? cut_normal : m > 0.0 ? -gradient / m : -direction;
    if (dot(n, direction) > 0.0) n = -n;
    float ln = dot(-direction, n);
    vec3 kCool = cool + alpha * color.rgb;
    vec3 kWarm = warm + beta * color.rgb;
    vec3 tone = 0.5 * (1.0 + ln) * kCool + 0.5 * (1.0 - ln) * kWarm;
    float w = min_gradient > 0.0 ? smoothstep(0.0, min_gradient, m) : 1.0;
    shaded = vec4(mix(color.rgb, tone, w), color.a);
}
