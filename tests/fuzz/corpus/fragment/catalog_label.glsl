/*--- mgr-fragment
name: catalog_label
doc: Each catalog object in its label colour (a transfer.label_colors of the catalog's objects output), where t <= limit.
stage: classify
requires: [volume]
inputs:
  x2u: {type: volume, doc: "A catalog.scene node's x2u output."}
  colors: {type: image2d, doc: "One RGBA texel per object id."}
  position: {type: vec3, builtin: position}
params:
  limit: {type: float, default: 1.0, min: 0.0, max: 2.0}
outputs:
  color: {type: vec4}
---*/
void mgr_catalog_label(sampler3D x2u, MgrVolume x2u_info, sampler2D colors, MgrImage colors_info, vec3 position,
                       float limit, out vec4 color)
{
    int id;
    float nearestT;
    mgr_catalog_uvt(x2u, x2u_info, position, id, nearestT);
    bool shown = id > 0 && id < int(colors_info.size.x) && nearestT <= limit;
    color = shown ? texelFetch(colors, ivec2(id, 0), 0) : vec4(0.0);
}
