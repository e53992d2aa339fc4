/*--- mgr-fragment
name: catalog_window
doc: "A window cut into one object by its own coordinates, like the seed's u in [0.3, 0.6], v in [0.5, 0.7] cut into an organ's wall: samples of catalog object `object` whose (u, v, t) lie inside the ranges become transparent; every other sample keeps its colour. Ranges are [low, high]; v's may wrap (low > high: across the seam at 0 / 1)."
stage: classify
requires: [volume]
inputs:
  color: {type: vec4}
  x2u: {type: volume, doc: "A catalog.scene node's x2u output."}
  position: {type: vec3, builtin: position}
params:
  object: {type: int, default: 1, min: 1, max: 65535, doc: "The catalog's object number (its shapes in order, from 1)."}
  u: {type: vec2, default: [0.3, 0.6], min: 0.0, max: 1.0, doc: "The window's range along the object."}
  v: {type: vec2, default: [0.5, 0.7], min: 0.0, max: 1.0, doc: "Its range around the object."}
  t: {type: vec2, default: [0.0, 1.0], min: 0.0, max: 2.0, doc: "Its range through the object: 0 the medial locus, 1 the boundary."}
outputs:
  windowed: {type: vec4}
---*/
void mgr_catalog_window(vec4 color, sampler3D x2u, MgrVolume x2u_info, vec3 position, int object, vec2 u, vec2 v, vec2 t,
                        out vec4 windowed)
{
    int id;
    float nearestT;
    vec3 uvt = mgr_catalog_uvt(x2u, x2u_info, position, id, nearestT);
    bool inU = uvt.x >= u.x && uvt.x <= u.y;
    bool inV = v.x <= v.y ? (uvt.y >= v.x && uvt.y <= v.y) : (uvt.y >= v.x || uvt.y <= v.y);
    bool inT = nearestT >= t.x && nearestT <= t.y;
    windowed = id == object && inU && inV && inT ? vec4(color.rgb, 0.0) : color;
}
