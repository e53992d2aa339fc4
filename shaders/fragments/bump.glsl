/*--- mgr-fragment
name: bump
doc: "Solid texture bumping on volume boundaries, caps and cut planes (the seed's Programs 8-9, Fig. 76; docs/appearance.md): a world-mapped solid texture is a height field over the face, and its differences one `step` along two directions in the face's plane tip the face's normal (three fetches; the tangent is the cardinal axis most nearly in the plane, made orthogonal to the normal). On a cap or a cut plane the face is the cut's, and the tipped normal goes out as bumped_cut_normal; elsewhere the face is the boundary the gradient stands for, and the gradient goes out turned as its normal is, its length kept. Wire both to phong's or gooch's gradient and cut_normal. strength 0 or a constant texture changes nothing."
stage: shade
requires: [bump]
inputs:
  gradient: {type: vec3, doc: "A gradient fragment's output: the boundary's normal is -gradient / |gradient|."}
  solid: {type: texture3d, doc: "The height field: a texture.procedural, texture.synthesis or texture.file node's texture (its luminance)."}
  position: {type: vec3, builtin: position}
  cut_normal: {type: vec3, builtin: cut_normal}
params:
  transform: {type: transform, default: {scale: 0.05}, doc: "World mm to texture coordinates, as solid_texture's: the same transform bumps where that fragment colours."}
  strength: {type: float, default: 4.0, min: 0.0, max: 100.0, ui: slider, doc: "The seed's C: how far a height difference of 1 between neighbours tips the normal."}
  boundaries: {type: bool, default: true, doc: "Bump the boundaries the gradient stands for too; false: caps and cut planes only (three fetches where a sample lies on one, none elsewhere)."}
  step: {type: float, default: 0.5, min: 0.01, max: 10.0, doc: "The seed's psz, in mm: the distance to the two neighbours the differences are taken to."}
outputs:
  bumped_gradient: {type: vec3, doc: "The gradient, its direction tipped off caps and cut planes (there: the gradient unchanged)."}
  bumped_cut_normal: {type: vec3, doc: "On a cap or a cut plane: its normal tipped; elsewhere 0."}
outside: {bumped_gradient: gradient, bumped_cut_normal: cut_normal}
region: {cap: cut_normal, unless: boundaries}  # off the boundaries, it acts on caps only
---*/
void mgr_bump(vec3 gradient, sampler3D solid, MgrTexture solid_info, vec3 position, vec3 cut_normal, mat4 transform,
              float strength, bool boundaries, float step, out vec3 bumped_gradient, out vec3 bumped_cut_normal)
{
    bumped_gradient = gradient;
    bumped_cut_normal = cut_normal;
    vec3 n;
    if (!mgr_bump_face(gradient, cut_normal, boundaries, n)) return;
    mgr_bump_hand_back(mgr_bump_world(solid, transform, position, n, step, strength), gradient, cut_normal, bumped_gradient,
                       bumped_cut_normal);
}
