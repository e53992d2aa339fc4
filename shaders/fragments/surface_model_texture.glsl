/*--- mgr-fragment
name: surface_model_texture
doc: "A model-space solid texture on a surface that carries (u, v, t) (a shape.medial boundary, a BYU mesh with its -uvt sidecar; the seed's Program 7, model mapping, Fig. 71): the texture coordinates are the split mapping of the vertices' (u, v, t) (Eqn. 6: p = u, q = 2v on the top and 2 - 2v on the bottom, s = 0.5 +- t/2), interpolated from the vertices, then `transform` -- as model_texture reads the volume, so a boundary (t = 1: s = 0 and 1, one texel layer under repeat) shows what the volume's outermost layer shows. No seam: a face across v = 0 / 1 interpolates q from both sides' near 0, never through 0.5. A mesh without (u, v, t) gets one texel everywhere."
stage: attributes
inputs:
  color: {type: vec4, doc: "The colour to texture (its opacity stays)."}
  solid: {type: texture3d, doc: "A texture.procedural, texture.synthesis or texture.file node's texture; a 2D image (texture.file, one texel deep) maps onto (u, v)."}
  split: {type: vec3, builtin: split}
params:
  transform: {type: transform, default: {scale: 1.0}, doc: "Split coordinates (p, q, s) to texture coordinates: {scale: [4, 2, 1]} repeats the texture four times along the object and twice around it."}
  amount: {type: float, default: 1.0, min: 0.0, max: 1.0, ui: slider, doc: "How much of the texel's colour replaces the input's."}
outputs:
  textured: {type: vec4}
  texel: {type: vec4, doc: "The texel itself."}
---*/
void mgr_surface_model_texture(vec4 color, sampler3D solid, MgrTexture solid_info, vec3 split, mat4 transform, float amount,
                               out vec4 textured, out vec4 texel)
{
    texel = textureLod(solid, (transform * vec4(split, 1.0)).xyz, 0.0);
    textured = vec4(mix(color.rgb, texel.rgb, amount * texel.a), color.a);
}
