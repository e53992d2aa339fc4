# yaml-language-server: $schema=../schemas/editor.schema.json
mgr: 1
doc: >
  Ranked, dynamic importance on the analytic pelvis (docs/importance.md; the seed's Figs. 112-114
  and Program 19): the prostate is rank 1, never hidden; the bladder is rank 2, culled where it
  would hide the prostate; the body's tissue and bone in front of both are culled inside their
  importance shadows. Both organs are tinted and outlined on top, and a light at the upper right
  casts their shadow onto the pelvis behind. As time goes from 0 to 1 the bladder fills along
  the phantom's displacement field: the anatomy, the surfaces and their importance shadows move
  together every frame, with nothing rebuilt (dynamic importance). View `slices` is the seed's
  slice-stack compositor on the same scene. Needs no data files.
nodes:
  pelvis:
    type: image.phantom
    kind: pelvis
    pelvis: {bladder_fill: 0.3, fill_to: 1.0}
    displacement: {convention: pull}
  filling: {type: image.field, volume: pelvis.displacement}
  pull: {type: shader.fragment, file: ../shaders/fragments/warp_pull.glsl, inputs: {field: filling}}

  prostate: {type: shape.mesh, labels: pelvis.labels, label: 4, importance: {rank: 1}}
  bladder: {type: shape.mesh, labels: pelvis.labels, label: 3, importance: {rank: 2, zoom: 0.2}}

  tf:
    type: transfer.function
    points:   # [HU, red, green, blue, opacity per mm]
      - [-1000, 0.0, 0.0, 0.0, 0.0]
      - [-200, 0.0, 0.0, 0.0, 0.0]
      - [-100, 0.80, 0.62, 0.50, 0.0]
      - [0, 0.78, 0.55, 0.48, 0.04]
      - [60, 0.85, 0.50, 0.45, 0.06]
      - [200, 0.95, 0.90, 0.80, 0.30]
      - [1200, 1.00, 1.00, 0.95, 0.90]
  ct: {type: shader.fragment, file: ../shaders/fragments/sample.glsl, inputs: {volume: pelvis.intensity, position: pull.warped}}
  gradient: {type: shader.fragment, file: ../shaders/fragments/gradient.glsl, inputs: {volume: pelvis.intensity, position: pull.warped}}
  classify: {type: shader.fragment, file: ../shaders/fragments/tf1d.glsl, inputs: {value: ct.value, lut: tf}}
  shade: {type: shader.fragment, file: ../shaders/fragments/phong.glsl, inputs: {color: classify.color, gradient: gradient.gradient}}

  # The organs: tinted (blue prostate, green bladder, as in Fig. 112), moved by the same field.
  blue: {type: shader.fragment, file: ../shaders/fragments/surface_color.glsl, params: {rgba: [0.30, 0.45, 1.0, 1.0]}}
  green: {type: shader.fragment, file: ../shaders/fragments/surface_color.glsl, params: {rgba: [0.35, 0.85, 0.40, 1.0]}}
  blue_lit: {type: shader.fragment, file: ../shaders/fragments/surface_phong.glsl, inputs: {color: blue.color}}
  green_lit: {type: shader.fragment, file: ../shaders/fragments/surface_phong.glsl, inputs: {color: green.color}}
  prostate_tint: {type: shader.surface, mesh: prostate, color: blue_lit.shaded, field: filling}
  bladder_tint: {type: shader.surface, mesh: bladder, color: green_lit.shaded, field: filling, opacity: 0.6}
  # Their outlines, drawn over everything (seed Program 19 step 5.3.3).
  none: {type: shader.fragment, file: ../shaders/fragments/surface_color.glsl, params: {rgba: [0, 0, 0, 0]}}
  outline:
    type: shader.fragment
    file: ../shaders/fragments/surface_contour.glsl
    inputs: {color: none.color}
    params: {line: [0.05, 0.10, 0.25, 1.0], fill: 0, threshold: 0.2}
  prostate_outline: {type: shader.surface, mesh: prostate, color: outline.outlined, field: filling, on_top: true}
  bladder_outline: {type: shader.surface, mesh: bladder, color: outline.outlined, field: filling, on_top: true}

  view:
    type: compositor.raycast
    volume: pelvis.intensity
    color: shade.shaded
    position: pull.warped
    step: 0.5
    surfaces: [prostate_tint, bladder_tint, prostate_outline, bladder_outline]
    shadow: {light: [250, -250, 300], darkness: 0.5}
  slices:
    type: compositor.slices
    volume: pelvis.intensity
    color: shade.shaded
    position: pull.warped
    planes: 256
    surfaces: [prostate_tint, bladder_tint, prostate_outline, bladder_outline]
    shadow: {light: [250, -250, 300], darkness: 0.5}
  plain:
    type: compositor.raycast
    doc: Without importance, for comparison.
    volume: pelvis.intensity
    color: shade.shaded
    position: pull.warped
    step: 0.5
output:
  size: [512, 512]
  view: view
  camera: {azimuth: -25, elevation: 60, target: [0, -45, -35], distance: 650}
