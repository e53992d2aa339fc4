/*--- mgr-fragment
name: warp_split
doc: "The clam-shell split (the seed's Program 14, Eqn 9): a plane through a hinge line divides the volume, and each half swings about the hinge line by angle * time, away from the plane on its own side. Samples whose source would lie across the plane, or in a preserved label, are empty; preserved labels (the seed's bone) stay in place. The halves open when the volume lies from the hinge in the direction normal x axis (the defaults: the hinge behind the patient, +y, and the halves swinging to the patient's left and right)."
stage: warp
requires: [volume]
inputs:
  labels: {type: labels, doc: "Which voxels are preserved (label values preserve_min to preserve_max)."}
  position: {type: vec3, builtin: position, doc: "Where the sample would be taken, world mm."}
  time: {type: float, builtin: time, doc: "The animation time; 0 leaves every sample in place."}
params:
  hinge: {type: vec3, default: [0.0, 120.0, 0.0], doc: "A point on the hinge line, world mm (LPS)."}
  axis: {type: vec3, default: [0.0, 0.0, 1.0], doc: "The hinge line's direction."}
  normal: {type: vec3, default: [1.0, 0.0, 0.0], doc: "The split plane's normal (made perpendicular to the axis); the plane holds the hinge line."}
  angle: {type: float, default: 0.81, min: -3.14, max: 3.14, ui: slider, doc: "Radians each half turns at time 1 (Program 14: 0.81, about 46 degrees)."}
  preserve_min: {type: int, default: 1, min: 0, doc: "The first label kept in place."}
  preserve_max: {type: int, default: 0, min: 0, doc: "The last label kept in place; below preserve_min: none."}
outputs:
  warped: {type: vec3, doc: "Where the sample is really taken, world mm; far outside every volume where it is empty."}
---*/
// p turned by `angle` radians about the unit axis a (Rodrigues).
vec3 mgr_split_turn(vec3 p, vec3 a, float angle)
{
    float c = cos(angle), s = sin(angle);
    return p * c + cross(a, p) * s + a * dot(a, p) * (1.0 - c);
}

void mgr_warp_split(usampler3D labels, MgrVolume labels_info, vec3 position, float time, vec3 hinge, vec3 axis, vec3 normal,
                    float angle, int preserve_min, int preserve_max, out vec3 warped)
{
    vec3 a = normalize(axis);
    vec3 n = normalize(normal - dot(normal, a) * a);
    int here = mgr_labels_value(labels, labels_info, position);
    if (angle * time == 0.0 || (here >= preserve_min && here <= preserve_max)) {
        warped = position;  // closed, or preserved: in place
        return;
    }
    float side = dot(position - hinge, n) >= 0.0 ? 1.0 : -1.0;
    vec3 source = hinge + mgr_split_turn(position - hinge, a, -side * angle * time);
    int there = mgr_labels_value(labels, labels_info, source);
    bool crossed = side * dot(source - hinge, n) < 0.0;
    bool copiesPreserved = there >= preserve_min && there <= preserve_max;
    warped = crossed || copiesPreserved ? vec3(1e9) : source;
}
