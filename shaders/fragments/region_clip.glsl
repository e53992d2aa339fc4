/*--- mgr-fragment
name: region_clip
doc: "A clip that cuts some regions only (the seed's V2: regions individually clipped away to expose what they hide): samples whose label is one of `regions` and that lie on the side of `plane` its normal points to become transparent; every other sample keeps its colour, so the same plane leaves the other organs and the unsegmented tissue whole. The cut faces are capped: a kept sample of a listed region within `cap` mm behind the plane (the point `cap` mm toward the eye is cut away) gets the plane's normal as `cap_normal`, which phong and gooch take as their cut_normal to light the face flat. A shade fragment: put it before the lighting."
stage: shade
requires: [volume]
inputs:
  color: {type: vec4}
  labels: {type: labels, doc: "The label map whose regions are cut."}
  plane: {type: plane, doc: "A shape.plane node: it removes the side its normal points to, as a compositor's clip does."}
  position: {type: vec3, builtin: position}
  direction: {type: vec3, builtin: direction}
  cut_normal: {type: vec3, builtin: cut_normal, doc: "Passed on as cap_normal where the sample is not on a cut face: a compositor clip's caps stay."}
params:
  regions: {type: vec4, default: [0.0, 0.0, 0.0, 0.0], min: 0.0, max: 65535.0, doc: "Up to four label values the plane cuts; 0: unused."}
  cap: {type: float, default: 1.0, min: 0.0, max: 100.0, doc: "The mm behind a cut face that are lit by the plane's normal (0: no caps)."}
outputs:
  clipped: {type: vec4}
  cap_normal: {type: vec3, doc: "On a cut face: the plane's unit normal; else the input cut_normal. Wire it to phong's or gooch's cut_normal."}
outside: {clipped: color, cap_normal: cut_normal}
region: {map: labels, values: regions}  # the listed labels' voxels
---*/
bool mgr_region_listed(int value, vec4 regions)
{
    return value > 0 && any(equal(vec4(float(value)), regions));
}

void mgr_region_clip(vec4 color, usampler3D labels, MgrVolume labels_info, MgrPlane plane, vec3 position, vec3 direction,
                     vec3 cut_normal, vec4 regions, float cap, out vec4 clipped, out vec3 cap_normal)
{
    bool listed = mgr_region_listed(mgr_labels_value(labels, labels_info, position), regions);
    float d = mgr_plane_distance(plane, position);
    bool removed = listed && d > 0.0;
    clipped = removed ? vec4(color.rgb, 0.0) : color;
    cap_normal = cut_normal;
    // A face only where the point toward the eye is itself cut away: of a listed region, on the
    // removed side (a face of the bladder, not the prostate's front seen through the cut).
    if (listed && !removed && cap > 0.0 && d > -cap) {
        vec3 nearer = position - cap * direction;
        if (mgr_plane_distance(plane, nearer) > 0.0 && mgr_region_listed(mgr_labels_value(labels, labels_info, nearer), regions))
            cap_normal = plane.normal;
    }
}
