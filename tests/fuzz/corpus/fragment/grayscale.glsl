/*--- mgr-fragment
name: grayscale
doc: "A grey level with an opacity ramp: the classic windowed CT look without a table."
stage: classify
inputs:
  level: {type: float, doc: "In [0, 1], e.g. a window's output."}
params:
  opacity: {type: float, default: 0.05, min: 0.0, max: 1.0, ui: slider, doc: "Alpha at level 1."}
outputs:
  color: {type: vec4}
---*/
void mgr_grayscale(float level, float opacity, out vec4 color)
{
    color = vec4(vec3(level), level * opacity);
}
