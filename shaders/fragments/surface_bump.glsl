/*--- mgr-fragment
name: surface_bump
doc: "Solid texture bumping on a surface (the seed's Programs 8-9, Fig. 76; docs/appearance.md): a world-mapped solid texture is a height field over the surface, and its differences one `step` along two directions in the tangent plane tip the surface normal (three fetches; the tangent is the cardinal axis most nearly in the plane, made orthogonal to the normal). Wire `bumped` to surface_phong's or surface_gooch's normal. strength 0 or a constant texture changes nothing."
stage: shade
requires: [bump]
inputs:
  solid: {type: texture3d, doc: "The height field: a texture.procedural, texture.synthesis or texture.file node's texture (its luminance)."}
  position: {type: vec3, builtin: position}
  normal: {type: vec3, builtin: normal}
params:
  transform: {type: transform, default: {scale: 0.05}, doc: "World mm to texture coordinates, as surface_solid_texture's."}
  strength: {type: float, default: 4.0, min: 0.0, max: 100.0, ui: slider, doc: "The seed's C: how far a height difference of 1 between neighbours tips the normal."}
  step: {type: float, default: 0.5, min: 0.01, max: 10.0, doc: "The seed's psz, in mm."}
outputs:
  bumped: {type: vec3, doc: "The normal tipped, unit length, still facing the viewer's side."}
---*/
void mgr_surface_bump(sampler3D solid, MgrTexture solid_info, vec3 position, vec3 normal, mat4 transform, float strength,
                      float step, out vec3 bumped)
{
    bumped = mgr_bump_world(solid, transform, position, normal, step, strength);
}
