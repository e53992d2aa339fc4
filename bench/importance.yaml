mgr: 1
doc: >
  The importance benchmark (docs/importance.md, bench/importance.sh): the pelvis phantom ray
  cast with its CT transfer function and Phong shading, and each importance method added. The
  volume is pulled along the bladder-filling field in every view. `dynamic` moves the important
  shapes with the field every frame; `static` takes them from a second phantom whose bladder is
  full, which is where the field has moved them at time 1: at --time 1 the two views cut the
  same holes, and differ only in how the shapes got there.
nodes:
  pelvis:
    type: image.phantom
    kind: pelvis
    pelvis: {bladder_fill: 0.3, fill_to: 1.0}
    displacement: {convention: pull}
  filling: {type: image.field, volume: pelvis.displacement}
  pull: {type: shader.fragment, file: ../shaders/fragments/warp_pull.glsl, inputs: {field: filling}}
  full: {type: image.phantom, kind: pelvis, pelvis: {bladder_fill: 1.0}}
  prostate_full: {type: shape.mesh, labels: full.labels, label: 4, importance: {rank: 1}}
  bladder_full: {type: shape.mesh, labels: full.labels, label: 3, importance: {rank: 2}}
  prostate: {type: shape.mesh, labels: pelvis.labels, label: 4, importance: {rank: 1}}
  bladder: {type: shape.mesh, labels: pelvis.labels, label: 3, importance: {rank: 2}}
  tf:
    type: transfer.function
    points:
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
  blue: {type: shader.fragment, file: ../shaders/fragments/surface_color.glsl, params: {rgba: [0.30, 0.45, 1.0, 1.0]}}
  green: {type: shader.fragment, file: ../shaders/fragments/surface_color.glsl, params: {rgba: [0.35, 0.85, 0.40, 1.0]}}
  prostate_still: {type: shader.surface, mesh: prostate, color: blue.color}
  bladder_still: {type: shader.surface, mesh: bladder, color: green.color}
  prostate_filled: {type: shader.surface, mesh: prostate_full, color: blue.color}
  bladder_filled: {type: shader.surface, mesh: bladder_full, color: green.color}
  prostate_moving: {type: shader.surface, mesh: prostate, color: blue.color, field: filling}
  bladder_moving: {type: shader.surface, mesh: bladder, color: green.color, field: filling}
  torch: {type: shape.flashlight, center: [0, -43, -48], radius: 30, edge: 4}

  plain: {type: compositor.raycast, volume: pelvis.intensity, color: shade.shaded, position: pull.warped}
  ranked:
    type: compositor.raycast
    doc: Two ranked important shapes culling the volume (not drawn).
    volume: pelvis.intensity
    color: shade.shaded
    position: pull.warped
    important: [prostate, bladder]
  tinted:
    type: compositor.raycast
    doc: The same with both drawn as tinted surfaces, culled by rank.
    volume: pelvis.intensity
    color: shade.shaded
    position: pull.warped
    surfaces: [prostate_still, bladder_still]
  static:
    type: compositor.raycast
    doc: The shapes where the field puts them at time 1, standing still.
    volume: pelvis.intensity
    color: shade.shaded
    position: pull.warped
    surfaces: [prostate_filled, bladder_filled]
  dynamic:
    type: compositor.raycast
    doc: The shapes move with the field every frame (dynamic importance).
    volume: pelvis.intensity
    color: shade.shaded
    position: pull.warped
    surfaces: [prostate_moving, bladder_moving]
  flashlight: {type: compositor.raycast, volume: pelvis.intensity, color: shade.shaded, position: pull.warped, important: [torch]}
  shadow:
    type: compositor.raycast
    volume: pelvis.intensity
    color: shade.shaded
    position: pull.warped
    surfaces: [prostate_still, bladder_still]
    shadow: {light: [250, -250, 300]}
output:
  size: [512, 512]
  view: plain
  camera: {azimuth: -25, elevation: 60}
