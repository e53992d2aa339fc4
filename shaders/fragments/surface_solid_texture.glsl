/*--- mgr-fragment
name: surface_solid_texture
doc: "A world-space solid texture on a surface (the seed's Program 7, world mapping): the surface point's world position (mm) through `transform` gives the texture coordinates, as solid_texture's do in the volume, so a surface and the volume inside it show the same texture where they meet. The texel's colour replaces the input's by `amount` (times the texel's alpha); the input's opacity is kept."
stage: attributes
inputs:
  color: {type: vec4, doc: "The colour to texture (its opacity stays): surface_color's, say."}
  solid: {type: texture3d, doc: "A texture.procedural, texture.synthesis or texture.file node's texture."}
  position: {type: vec3, builtin: position}
params:
  transform: {type: transform, default: {scale: 0.05}, doc: "World mm to texture coordinates: a similarity {scale, rotate, translate} or {matrix}; scale is periods per mm."}
  amount: {type: float, default: 1.0, min: 0.0, max: 1.0, ui: slider, doc: "How much of the texel's colour replaces the input's."}
outputs:
  textured: {type: vec4}
  texel: {type: vec4, doc: "The texel itself."}
---*/
void mgr_surface_solid_texture(vec4 color, sampler3D solid, MgrTexture solid_info, vec3 position, mat4 transform,
                               float amount, out vec4 textured, out vec4 texel)
{
    texel = textureLod(solid, (transform * vec4(position, 1.0)).xyz, 0.0);
    textured = vec4(mix(color.rgb, texel.rgb, amount * texel.a), color.a);
}
