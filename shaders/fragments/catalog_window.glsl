/*--- mgr-fragment
name: catalog_window
doc: "A window cut into one object by its own coordinates, like the seed's u in [0.3, 0.6], v in [0.5, 0.7] cut into an organ's wall: samples of catalog object `object` whose (u, v, t) lie inside the ranges become transparent; every other sample keeps its colour. Ranges are [low, high]; v's may wrap (low > high: across the seam at 0 / 1). The window's faces are capped: a sample of the object within `cap` mm behind a face (the point `cap` mm toward the eye is in the window) gets that face's normal as `cap_normal`, which phong and gooch take as their cut_normal to light the face flat."
stage: classify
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
    if (removed || id != object || cap <= 0.0) return;
    int backId;
    float backT;
    vec3 back = mgr_catalog_uvt(x2u, x2u_info, position - cap * direction, backId, backT);
    if (backId != object || !mgr_window_holds(back, backT, u, v, t)) return;
    // Behind a face: the face of the coordinate the sample is furthest outside, in mm.
    vec3 grad[3];
    mgr_window_gradients(x2u, x2u_info, position, grad);
    vec3 excess = mgr_window_excess(uvt, nearestT, u, v, t);
    float best = -1.0;
    for (int c = 0; c < 3; ++c) {
        float m = length(grad[c]);
        float mm = m > 0.0 ? excess[c] / m : 0.0;
        if (excess[c] > 0.0 && m > 0.0 && mm > best) {
            best = mm;
            cap_normal = grad[c] / m;
        }
    }
}
