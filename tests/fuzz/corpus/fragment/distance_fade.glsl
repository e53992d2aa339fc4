/*--- mgr-fragment
name: distance_fade
doc: "Distance opacity (seed Program 5) with its denominator corrected: z = (d - near) / (far - near), alpha *= 1 - z. Near material fades out, revealing what is behind it."
stage: classify
inputs:
  color: {type: vec4}
  distance: {type: float, builtin: distance}
params:
  near: {type: float, default: 0.0, doc: "mm from the eye where the fade starts (full opacity before)."}
  far: {type: float, default: 1000.0, doc: "mm from the eye where the opacity reaches 0."}
  invert: {type: bool, default: false, doc: "Fade the far material instead (alpha *= z)."}
outputs:
  modulated: {type: vec4}
---*/
void mgr_distance_fade(vec4 color, float distance, float near, float far, bool invert, out vec4 modulated)
{
    // The seed prints (near - far): with near < far that is negative and z runs below 0.
    float z = clamp((distance - near) / max(far - near, 1e-3), 0.0, 1.0);
    modulated = vec4(color.rgb, color.a * (invert ? z : 1.0 - z));
}
