mgr: 1
doc: >
  The speed benchmark of local deformation (docs/benchmarks.md, the seed's Table 4 row 5):
  the same ray caster over the analytic pelvis, plain ('plain') and pulled along the
  phantom's bladder-filling field ('warped', warp_pull with the dose fixed in world as
  scenes/pelvis_planning.yaml has it). Run: mgr bench bench/pelvis_deformation.yaml
  --view plain, then --view warped (the time going 0 to 1 along the orbit), in one session.
nodes:
  pelvis:
    type: image.phantom
    kind: pelvis
    pelvis: {bladder_fill: 0.25, fill_to: 1.0}
    displacement: {convention: pull}
  filling: {type: image.field, volume: pelvis.displacement}
  pull: {type: shader.fragment, file: ../shaders/fragments/warp_pull.glsl, inputs: {field: filling}}
  tf:
    type: transfer.function
    points:   # [HU, red, green, blue, opacity per mm]
      - [-1000, 0.0, 0.0, 0.0, 0.0]
      - [-200, 0.0, 0.0, 0.0, 0.0]
      - [-100, 0.80, 0.65, 0.45, 0.0]
      - [0, 0.75, 0.50, 0.45, 0.002]
      - [60, 0.85, 0.45, 0.40, 0.003]
      - [200, 0.95, 0.90, 0.80, 0.20]
      - [1200, 1.00, 1.00, 0.95, 0.80]
  ct: {type: shader.fragment, file: ../shaders/fragments/sample.glsl, inputs: {volume: pelvis.intensity}}
  gradient: {type: shader.fragment, file: ../shaders/fragments/gradient.glsl, inputs: {volume: pelvis.intensity}}
  classify: {type: shader.fragment, file: ../shaders/fragments/tf1d.glsl, inputs: {value: ct.value, lut: tf}}
  fixed: {type: shader.fragment, file: ../shaders/fragments/unwarped.glsl}
  dose: {type: shader.fragment, file: ../shaders/fragments/sample.glsl, inputs: {volume: pelvis.dose, position: fixed.position}}
  overlay:
    type: shader.fragment
    file: ../shaders/fragments/dose_overlay.glsl
    inputs: {color: classify.color, dose: dose.value}
    params: {threshold: 50, maximum: 78, opacity: 0.08}
  shade: {type: shader.fragment, file: ../shaders/fragments/phong.glsl, inputs: {color: overlay.tinted, gradient: gradient.gradient}}
  plain: {type: compositor.raycast, volume: pelvis.intensity, color: shade.shaded, step: 0.5}
  warped: {type: compositor.raycast, volume: pelvis.intensity, color: shade.shaded, position: pull.warped, step: 0.5}
output:
  size: [512, 512]
  view: warped
  camera: {azimuth: -30, elevation: 25}
