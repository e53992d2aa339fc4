/*--- mgr-fragment
name: warp_pull
doc: "Pulls each sample along a displacement field (the seed's Program 15): the sample at X is taken at X + amount * time * H(X), so content moves by -amount * time * H. Chain fields by wiring one warp_pull's `warped` into the next one's `position` (X1 = X + t H0(X), X2 = X1 + t H1(X1)). Outside the field's grid H is 0: the sample stays where it is."
stage: warp
requires: [volume]
reach: {field: field, amount: amount}  # moves a sample at most |amount| x the field's largest displacement
inputs:
  field: {type: field, doc: "The displacement field (image.field), world mm."}
  position: {type: vec3, builtin: position, doc: "Where the sample would be taken, world mm: the ray's point, or the previous warp's output."}
  time: {type: float, builtin: time, doc: "The animation time; 0 leaves every sample in place."}
params:
  amount: {type: float, default: 1.0, min: -10.0, max: 10.0, ui: slider, doc: "Multiplies the displacement; -1 reverses it."}
outputs:
  warped: {type: vec3, doc: "Where the sample is really taken, world mm (bind to the compositor's position sink)."}
---*/
void mgr_warp_pull(sampler3D field, MgrVolume field_info, vec3 position, float time, float amount, out vec3 warped)
{
    vec3 tex = mgr_volume_tex(field_info, position);
    // A branch, not a select: a group of samples outside the field's box (or at time 0) skips
    // the fetch. scale and offset decode an 8-bit field (1 and 0 for float ones).
    warped = position;
    if (amount * time != 0.0 && mgr_volume_inside_at(tex))
        warped += amount * time * (textureLod(field, tex, 0.0).rgb * field_info.scale + field_info.offset);
}
