/*--- mgr-fragment
name: surface_uvt_texture
doc: "A 2D image wrapped on a surface by its object coordinates: s = u * repeat_u along the object, t = v * repeat_v around it (the seed's texture along u on the duodenum, Program 1)."
stage: attributes
inputs:
  image: {type: image2d, doc: "An image.2d node's image."}
  uvt: {type: vec3, builtin: uvt}
params:
  repeat_u: {type: float, default: 1.0, min: 0.01, max: 100.0, doc: "Copies of the image along u."}
  repeat_v: {type: float, default: 1.0, min: 0.01, max: 100.0, doc: "Copies of the image around v."}
outputs:
  color: {type: vec4}
---*/
void mgr_surface_uvt_texture(sampler2D image, MgrImage image_info, vec3 uvt, float repeat_u, float repeat_v, out vec4 color)
{
    // fract() repeats whatever wrap mode the image has; v's seam at 0 / 1 meets itself.
    vec2 st = fract(vec2(uvt.x * repeat_u, uvt.y * repeat_v));
    color = texture(image, st);
}
