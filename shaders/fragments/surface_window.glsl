/*--- mgr-fragment
name: surface_window
doc: "A window cut into a surface by its own (u, v): where the mesh's u and v lie in the ranges the surface is transparent, as catalog_window cuts the volume (the seed's window in an organ's wall). v's range may wrap (low > high). Needs a mesh with (u, v, t): shape.medial's surface, shape.onion's, a BYU file with its -uvt sidecar."
stage: composite
inputs:
  color: {type: vec4}
  uvt: {type: vec3, builtin: uvt}
params:
  u: {type: vec2, default: [0.3, 0.6], min: 0.0, max: 1.0, doc: "The window's range along the object."}
  v: {type: vec2, default: [0.5, 0.7], min: 0.0, max: 1.0, doc: "Its range around the object."}
outputs:
  windowed: {type: vec4}
---*/
void mgr_surface_window(vec4 color, vec3 uvt, vec2 u, vec2 v, out vec4 windowed)
{
    bool inU = uvt.x >= u.x && uvt.x <= u.y;
    bool inV = v.x <= v.y ? (uvt.y >= v.x && uvt.y <= v.y) : (uvt.y >= v.x || uvt.y <= v.y);
    windowed = inU && inV ? vec4(color.rgb, 0.0) : color;
}
