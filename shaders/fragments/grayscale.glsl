/*--- mgr-fragment
name: grayscale
doc: "A grey level with an opacity ramp: the classic windowed CT look without a table."
stage: classify
inputs:
  level: {type: float, doc: "In [0, 1], e.g. a window's output."}
params:
  opacity: {type: float, default: 0.05, min: 0.0, max: 1.0, ui: slider, doc: "Alpha at level 1."}
  ramp: {type: bool, default: true, doc: "Alpha grows with the level (a volume's look); false: alpha is 'opacity' at every level (a slice's or a cut plane's look)."}
outputs:
  color: {type: vec4}
---*/
void mgr_grayscale(float level, float opacity, bool ramp, out vec4 color)
{
    color = vec4(vec3(level), ramp ? level * opacity : opacity);
}
