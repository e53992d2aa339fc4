/*--- mgr-fragment
name: gradient
doc: The volume's gradient at the sample by central differences, in data units per mm.
stage: fetch
requires: [volume]
inputs:
  volume: {type: volume}
  position: {type: vec3, builtin: position}
outputs:
  gradient: {type: vec3, doc: "Points from low to high values (air to bone)."}
  magnitude: {type: float}
---*/
void mgr_gradient(sampler3D volume, MgrVolume volume_info, vec3 position, out vec3 gradient, out float magnitude)
{
    gradient = mgr_volume_gradient(volume, volume_info, position);
    magnitude = length(gradient);
}
