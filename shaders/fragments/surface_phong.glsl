/*--- mgr-fragment
name: surface_phong
doc: Blinn-Phong on a surface with a headlight, the mesh's interpolated normal, two-sided.
stage: shade
inputs:
  color: {type: vec4}
  normal: {type: vec3, builtin: normal}
  direction: {type: vec3, builtin: direction}
params:
  ambient: {type: float, default: 0.25, min: 0.0, max: 1.0, ui: slider}
  diffuse: {type: float, default: 0.75, min: 0.0, max: 1.0, ui: slider}
  specular: {type: float, default: 0.3, min: 0.0, max: 1.0, ui: slider}
  shininess: {type: float, default: 24.0, min: 1.0, max: 200.0, ui: slider}
outputs:
  shaded: {type: vec4}
---*/
void mgr_surface_phong(vec4 color, vec3 normal, vec3 direction, float ambient, float diffuse, float specular,
                       float shininess, out vec4 shaded)
{
    vec3 l = -direction;  // a headlight: light comes from the eye
    vec3 h = normalize(l - direction);
    float lit = ambient + diffuse * max(dot(normal, l), 0.0);
    float shine = specular * pow(max(dot(normal, h), 0.0), shininess);
    shaded = vec4(color.rgb * lit + vec3(shine), color.a);
}
