/*--- mgr-fragment
name: model_bump
doc: "Solid texture bumping in model space (the seed's Programs 8-9 on model-space surfaces: the boundary, onion skins, and the caps and cut planes through an object; docs/appearance.md): as bump, but the height field is read through the catalog's split coordinates (Eqn. 6) and `transform`, as model_texture reads its colour, so the relief follows the object -- ridges of a fibre texture run along u. Inside the catalog object only (t <= 1 at the nearest voxel); elsewhere the gradient and the cut normal pass unchanged."
stage: shade
requires: [volume, bump]
inputs:
  gradient: {type: vec3, doc: "A gradient fragment's output: the boundary's normal is -gradient / |gradient|."}
  solid: {type: texture3d, doc: "The height field (its luminance)."}
  x2u: {type: volume, doc: "A catalog.scene node's x2u output."}
  position: {type: vec3, builtin: position}
  cut_normal: {type: vec3, builtin: cut_normal}
params:
  object: {type: int, default: 0, min: 0, max: 65535, doc: "The catalog's object number (from 1); 0: every object."}
  transform: {type: transform, default: {scale: 1.0}, doc: "Split coordinates (p, q, s) to texture coordinates, as model_texture's."}
  strength: {type: float, default: 4.0, min: 0.0, max: 100.0, ui: slider, doc: "The seed's C."}
  boundaries: {type: bool, default: true, doc: "Bump the boundaries the gradient stands for too; false: caps and cut planes only (three fetches where a sample lies on one, none elsewhere)."}
  step: {type: float, default: 0.5, min: 0.01, max: 10.0, doc: "The seed's psz, in mm."}
outputs:
  bumped_gradient: {type: vec3, doc: "The gradient, its direction tipped inside the object off caps and cut planes."}
  bumped_cut_normal: {type: vec3, doc: "On a cap or a cut plane inside the object: its normal tipped; elsewhere the cut normal as it came."}
outside: {bumped_gradient: gradient, bumped_cut_normal: cut_normal}
region: {map: x2u, component: 3, values: object}  # the object's voxels (3: x2u's object channel)
---*/
// The same three points as mgr_bump_world's, each through the catalog's split coordinates
// (Eqn. 6) and the transform: three x2u fetches and three texture fetches.
vec3 mgr_bump_model(sampler3D solid, sampler3D x2u, MgrVolume x2u_info, mat4 transform, vec3 x, vec3 n, float step,
                    float strength)
{
    vec3 t = mgr_bump_tangent(n);
    vec3 b = cross(n, t);
    float r = mgr_bump_height(textureLod(solid, (transform * vec4(mgr_catalog_split_at(x2u, x2u_info, x), 1.0)).xyz, 0.0));
    float r_t = mgr_bump_height(textureLod(solid, (transform * vec4(mgr_catalog_split_at(x2u, x2u_info, x + step * t), 1.0)).xyz, 0.0));
    float r_b = mgr_bump_height(textureLod(solid, (transform * vec4(mgr_catalog_split_at(x2u, x2u_info, x + step * b), 1.0)).xyz, 0.0));
    return mgr_bump_tip(n, t, r, r_t, r_b, strength);
}

void mgr_model_bump(vec3 gradient, sampler3D solid, MgrTexture solid_info, sampler3D x2u, MgrVolume x2u_info, vec3 position,
                    vec3 cut_normal, int object, mat4 transform, float strength, bool boundaries, float step,
                    out vec3 bumped_gradient, out vec3 bumped_cut_normal)
{
    bumped_gradient = gradient;
    bumped_cut_normal = cut_normal;
    int id;
    float nearestT;
    mgr_catalog_nearest(x2u, x2u_info, position, id, nearestT);
    vec3 n;
    if (id == 0 || (object != 0 && id != object) || nearestT > 1.0 || !mgr_bump_face(gradient, cut_normal, boundaries, n)) return;
    mgr_bump_hand_back(mgr_bump_model(solid, x2u, x2u_info, transform, position, n, step, strength), gradient, cut_normal,
                       bumped_gradient, bumped_cut_normal);
}
