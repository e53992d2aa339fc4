/*--- mgr-fragment
name: model_texture
doc: "A model-space solid texture (the seed's Program 7, model mapping, Figs. 71, 76): inside a catalog object the texture coordinates are the object's own, through the split mapping (Eqn. 6: p = u, q = 2v on the top and 2 - 2v on the bottom, s = 0.5 +- t/2; the medial locus at s = 0.5, the boundary at s = 0 and 1), then `transform` -- so the texture follows the object: fibres along p run along it, bands in s are onion layers, whatever its pose. The split coordinates are interpolated as the catalog stores them, so v = 0.2 on the top and 0.8 on the bottom meet at the medial sheet as q = 0.4, never v = 0.4. Outside the object the colour passes unchanged."
stage: classify
requires: [volume]
inputs:
  color: {type: vec4, doc: "The colour to texture (its opacity stays)."}
  solid: {type: texture3d, doc: "A texture.procedural or texture.file node's texture."}
  x2u: {type: volume, doc: "A catalog.scene node's x2u output."}
  position: {type: vec3, builtin: position}
params:
  object: {type: int, default: 0, min: 0, max: 65535, doc: "The catalog's object number (its shapes in order, from 1); 0: every object."}
  transform: {type: transform, default: {scale: 1.0}, doc: "Split coordinates (p, q, s) to texture coordinates: {scale: [4, 2, 1]} repeats the texture four times along the object and twice around it."}
  amount: {type: float, default: 1.0, min: 0.0, max: 1.0, ui: slider, doc: "How much of the texel's colour replaces the input's."}
outputs:
  textured: {type: vec4}
  texel: {type: vec4, doc: "The texel inside the object, else 0."}
outside: {textured: color, texel: 0}
region: {map: x2u, component: 3, values: object}  # the object's voxels (3: x2u's object channel)
---*/
void mgr_model_texture(vec4 color, sampler3D solid, MgrTexture solid_info, sampler3D x2u, MgrVolume x2u_info, vec3 position,
                       int object, mat4 transform, float amount, out vec4 textured, out vec4 texel)
{
    int id;
    float nearestT;
    vec3 pqs = mgr_catalog_split(x2u, x2u_info, position, id, nearestT);
    bool inside = id > 0 && (object == 0 || id == object) && nearestT <= 1.0;
    texel = inside ? textureLod(solid, (transform * vec4(pqs, 1.0)).xyz, 0.0) : vec4(0.0);
    textured = vec4(mix(color.rgb, texel.rgb, amount * texel.a), color.a);
}
