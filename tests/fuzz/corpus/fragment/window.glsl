/*--- mgr-fragment
name: window
doc: Maps [center - width/2, center + width/2] onto [0, 1], clamped (seed Eqn. 4, corrected).
stage: classify
inputs:
  value: {type: float, doc: "Sample in image units (HU for CT)."}
params:
  center: {type: float, default: 40.0, ui: slider}
  width: {type: float, default: 400.0, min: 1.0, ui: slider}
outputs:
  windowed: {type: float}
---*/
void mgr_window(float value, float center, float width, out float windowed)
{
    // The schema enforces width >= 1, so no divide-by-zero guard.
    float bottom = center - 0.5 * width;
    windowed = clamp((value - bottom) / width, 0.0, 1.0);
}
