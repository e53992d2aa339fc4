/*--- mgr-fragment
name: phong
doc: Blinn-Phong with a headlight, the gradient as the normal; flat regions stay unshaded.
stage: shade
inputs:
  color: {type: vec4}
  gradient: {type: vec3}
  direction: {type: vec3, builtin: direction}
  cut_normal: {type: vec3, builtin: cut_normal, doc: "On a clip's cap, its normal: the cut face is lit as a flat face."}
params:
  ambient: {type: float, default: 0.25, min: 0.0, max: 1.0, ui: slider}
  diffuse: {type: float, default: 0.75, min: 0.0, max: 1.0, ui: slider}
  specular: {type: float, default: 0.3, min: 0.0, max: 1.0, ui: slider}
  shininess: {type: float, default: 24.0, min: 1.0, max: 200.0, ui: slider}
  min_gradient: {type: float, default: 10.0, min: 0.0, doc: "Gradient magnitude (data units per mm) below which shading fades out."}
outputs:
  shaded: {type: vec4}
---*/
void mgr_phong(vec4 color, vec3 gradient, vec3 direction, vec3 cut_normal, float ambient, float diffuse, float specular,
               float shininess, float min_gradient, out vec4 shaded)
{
    // A cap is a flat cut face: its normal, fully shaded, whatever the gradient inside.
    bool cap = dot(cut_normal, cut_normal) > 0.0;
    float m = cap ? 1e30 : length(gradient);
    // Two-sided: the normal faces the viewer whichever way the gradient points.
    vec3 n = cap ? cut_normal : m > 0.0 ? -gradient / m : -direction;
    if (dot(n, direction) > 0.0) n = -n;
    vec3 l = -direction;  // a headlight: light comes from the eye
    vec3 h = normalize(l - direction);
    float lit = ambient + diffuse * max(dot(n, l), 0.0);
    float shine = specular * pow(max(dot(n, h), 0.0), shininess);
    float w = min_gradient > 0.0 ? smoothstep(0.0, min_gradient, m) : 1.0;
    shaded = vec4(mix(color.rgb, color.rgb * lit + vec3(shine), w), color.a);
}
