/*--- mgr-fragment
name: surface_catalog_window
doc: "A window cut into a surface by the catalog's object coordinates at each pixel, for surfaces without their own (u, v, t) (a mesh from labels or a file): where the catalog puts the surface point in object `object` with (u, v, t) inside the ranges, the surface is transparent, as catalog_window cuts the volume. Ranges are [low, high]; v's may wrap (low > high). A surface on an object's boundary lies near t = 1, on either side of it, hence t's default [0, 2]."
stage: composite
requires: [volume, window]
inputs:
  color: {type: vec4}
  x2u: {type: volume, doc: "A catalog.scene node's x2u output."}
  position: {type: vec3, builtin: position}
params:
  object: {type: int, default: 1, min: 1, max: 65535, doc: "The catalog's object number (its shapes in order, from 1)."}
  u: {type: vec2, default: [0.3, 0.6], min: 0.0, max: 1.0, doc: "The window's range along the object."}
  v: {type: vec2, default: [0.5, 0.7], min: 0.0, max: 1.0, doc: "Its range around the object."}
  t: {type: vec2, default: [0.0, 2.0], min: 0.0, max: 2.0, doc: "Its range through the object: 0 the medial locus, 1 the boundary, up to 2 its collar."}
outputs:
  windowed: {type: vec4}
---*/
void mgr_surface_catalog_window(vec4 color, sampler3D x2u, MgrVolume x2u_info, vec3 position, int object, vec2 u, vec2 v,
                                vec2 t, out vec4 windowed)
{
    int id;
    float nearestT;
    vec3 uvt = mgr_catalog_uvt(x2u, x2u_info, position, id, nearestT);
    windowed = id == object && mgr_window_holds(uvt, nearestT, u, v, t) ? vec4(color.rgb, 0.0) : color;
}
