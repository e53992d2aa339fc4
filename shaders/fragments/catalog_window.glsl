/*--- mgr-fragment
name: catalog_window
doc: "A window cut into one object by its own coordinates, like the seed's u in [0.3, 0.6], v in [0.5, 0.7] cut into an organ's wall: samples of catalog object `object` whose (u, v, t) lie inside the ranges become transparent; every other sample keeps its colour. Ranges are [low, high]; v's may wrap (low > high: across the seam at 0 / 1). The window's faces are capped: a sample of the object within `cap` mm behind a face (the point `cap` mm toward the eye is in the window) gets that face's normal as `cap_normal`, which phong and gooch take as their cut_normal to light the face flat. A shade fragment, so that its `direction` (for the caps) leaves empty-space skipping on: put it before the lighting."
stage: shade
requires: [volume, window]
inputs:
  color: {type: vec4}
  x2u: {type: volume, doc: "A catalog.scene node's x2u output."}
  position: {type: vec3, builtin: position}
  direction: {type: vec3, builtin: direction}
  cut_normal: {type: vec3, builtin: cut_normal, doc: "Passed on as cap_normal where the sample is not on a window's face: a clip's caps stay."}
params:
  object: {type: int, default: 1, min: 1, max: 65535, doc: "The catalog's object number (its shapes in order, from 1)."}
  u: {type: vec2, default: [0.3, 0.6], min: 0.0, max: 1.0, doc: "The window's range along the object."}
  v: {type: vec2, default: [0.5, 0.7], min: 0.0, max: 1.0, doc: "Its range around the object."}
  t: {type: vec2, default: [0.0, 1.0], min: 0.0, max: 2.0, doc: "Its range through the object: 0 the medial locus, 1 the boundary."}
  cap: {type: float, default: 1.0, min: 0.0, max: 100.0, doc: "The mm behind a window's face that are lit by the face's normal (0: no caps)."}
outputs:
  windowed: {type: vec4}
  cap_normal: {type: vec3, doc: "On a window's face: the face's unit normal (the gradient of the coordinate it bounds); else the input cut_normal. Wire it to phong's or gooch's cut_normal."}
outside: {windowed: color, cap_normal: cut_normal}
region: {map: x2u, component: 3, values: object}  # the object's voxels (3: x2u's object channel)
---*/
void mgr_catalog_window(vec4 color, sampler3D x2u, MgrVolume x2u_info, vec3 position, vec3 direction, vec3 cut_normal,
                        int object, vec2 u, vec2 v, vec2 t, float cap, out vec4 windowed, out vec3 cap_normal)
{
    int id;
    float nearestT;
    vec3 uvt = mgr_catalog_uvt(x2u, x2u_info, position, id, nearestT);
    bool removed = id == object && mgr_window_holds(uvt, nearestT, u, v, t);
    windowed = removed ? vec4(color.rgb, 0.0) : color;
    cap_normal = cut_normal;
    // Branches, not early returns: llvmpipe may then skip the lookups for a group of samples
    // none of which is behind a window's face.
    if (!removed && id == object && cap > 0.0) {
        int backId;
        float backT;
        vec3 back = mgr_catalog_uvt(x2u, x2u_info, position - cap * direction, backId, backT);
        if (backId == object && mgr_window_holds(back, backT, u, v, t)) {
            // Behind a face: the face of the coordinate the sample is furthest outside, in mm.
            vec3 n = mgr_window_face_normal(x2u, x2u_info, position, mgr_window_excess(uvt, nearestT, u, v, t));
            if (dot(n, n) > 0.0) cap_normal = n;
        }
    }
}
