/*--- mgr-fragment
name: morph
doc: "Morphs between two images along a registration field (the seed's Eqn 10, corrected): I_t(x) = (1 - t) I0(x + t H(x)) + t I1(x - (1 - t) H(x)), with H the pull from I1 to I0 (I1(x) ~ I0(x + H(x)), what a registration of I1 onto I0 gives). t = 0 is I0 and t = 1 is I1 exactly; where H explains the change, every frame is I0 moved a fraction t along it, and the intensity change the field cannot explain (gas, contrast) fades in linearly. Outside an image, its outside value (its smallest)."
stage: fetch
requires: [volume]
same_grid: [from, to]
inputs:
  from: {type: volume, doc: "I0, shown at time 0."}
  to: {type: volume, doc: "I1, shown at time 1, on I0's grid."}
  field: {type: field, doc: "H, world mm: I1(x) ~ I0(x + H(x))."}
  position: {type: vec3, builtin: position}
  time: {type: float, builtin: time}
outputs:
  value: {type: float, doc: "Data units of the images."}
---*/
float mgr_morph_sample(sampler3D image, MgrVolume info, vec3 world)
{
    vec3 tex = mgr_volume_tex(info, world);
    return mgr_volume_inside_at(tex) ? mgr_volume_value_at(image, info, tex) : info.range.x;
}

void mgr_morph(sampler3D from, MgrVolume from_info, sampler3D to, MgrVolume to_info, sampler3D field, MgrVolume field_info,
               vec3 position, float time, out float value)
{
    vec3 tex = mgr_volume_tex(field_info, position);
    vec3 h = mgr_volume_inside_at(tex) ? textureLod(field, tex, 0.0).rgb : vec3(0.0);
    float a = mgr_morph_sample(from, from_info, position + time * h);
    float b = mgr_morph_sample(to, to_info, position - (1.0 - time) * h);
    value = (1.0 - time) * a + time * b;  // not mix(): exactly a at 0 and b at 1
}
