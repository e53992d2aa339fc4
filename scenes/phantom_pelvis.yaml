# yaml-language-server: $schema=../schemas/editor.schema.json
mgr: 1
doc: >
  The analytic pelvis phantom (image.phantom): CT-like HU rendered with a soft-tissue and bone
  transfer function, and the prostate dose on its own coarser grid shown in red where it is
  high. Needs no data files.
nodes:
  pelvis: {type: image.phantom, kind: pelvis}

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
  dose: {type: shader.fragment, file: ../shaders/fragments/sample.glsl, inputs: {volume: pelvis.dose}}
  overlay:
    type: shader.fragment
    file: ../shaders/fragments/dose_overlay.glsl
    inputs: {color: classify.color, dose: dose.value}
    params: {threshold: 50, maximum: 78, opacity: 0.08}
  shade:
    type: shader.fragment
    file: ../shaders/fragments/phong.glsl
    inputs: {color: overlay.tinted, gradient: gradient.gradient}
  view: {type: compositor.raycast, volume: pelvis.intensity, color: shade.shaded, step: 0.5}
output:
  size: [512, 512]
  view: view
  camera: {azimuth: -30, elevation: 25}
