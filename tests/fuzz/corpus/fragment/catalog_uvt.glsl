/*--- mgr-fragment
name: catalog_uvt
doc: "Object coordinates as colour, like the seed's Figs. 62 and 67: red = u (along), green = v (around), blue = t (through), inside the catalog's objects (t <= limit)."
stage: classify
requires: [volume]
inputs:
  x2u: {type: volume, doc: "A catalog.scene node's x2u output."}
  position: {type: vec3, builtin: position}
params:
  limit: {type: float, default: 1.0, min: 0.0, max: 2.0, doc: "Largest t shown: 1 the objects, up to 2 their collars."}
  opacity: {type: float, default: 0.3, min: 0.0, max: 1.0, ui: slider}
outputs:
  color: {type: vec4}
  uvt: {type: vec3}
  object: {type: float}
---*/
void mgr_catalog_uvt(sampler3D x2u, MgrVolume x2u_info, vec3 position, float limit, float opacity, out vec4 color,
                     out vec3 uvt, out float object)
{
    int id;
    float nearestT;
    uvt = mgr_catalog_uvt(x2u, x2u_info, position, id, nearestT);
    object = float(id);
    bool shown = id > 0 && nearestT <= limit;
    color = shown ? vec4(uvt.x, uvt.y, clamp(uvt.z, 0.0, 1.0), opacity) : vec4(0.0);
}
