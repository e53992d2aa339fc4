/*--- mgr-fragment
name: sample
doc: The volume's value at the sample, trilinear, in data units (HU for CT); outside its box, its smallest value (air for a CT).
stage: fetch
requires: [volume]
inputs:
  volume: {type: volume, doc: "The volume to sample."}
  position: {type: vec3, builtin: position, doc: "The sample, world mm."}
outputs:
  value: {type: float, doc: "Data units."}
  inside: {type: float, doc: "1 inside the volume's box, 0 outside."}
---*/
void mgr_sample(sampler3D volume, MgrVolume volume_info, vec3 position, out float value, out float inside)
{
    vec3 tex = mgr_volume_tex(volume_info, position);
    inside = mgr_volume_inside_at(tex) ? 1.0 : 0.0;
    value = inside > 0.0 ? mgr_volume_value_at(volume, volume_info, tex) : volume_info.range.x;
}
