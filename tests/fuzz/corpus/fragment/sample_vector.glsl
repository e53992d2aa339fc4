/*--- mgr-fragment
name: sample_vector
doc: A multi-component volume's value at the sample (a precomputed gradient, a displacement field), trilinear; 0 outside.
stage: fetch
requires: [volume]
inputs:
  volume: {type: volume}
  position: {type: vec3, builtin: position}
outputs:
  value: {type: vec3}
---*/
void mgr_sample_vector(sampler3D volume, MgrVolume volume_info, vec3 position, out vec3 value)
{
    vec3 tex = mgr_volume_tex(volume_info, position);
    value = mgr_volume_inside_at(tex) ? textureLod(volume, tex, 0.0).rgb * volume_info.scale + volume_info.offset : vec3(0.0);
}
