# yaml-language-server: $schema=../schemas/editor.schema.json
mgr: 1
doc: >
  The clam-shell split (the seed's Program 14) on the analytic pelvis: the body is cut by the
  mid-sagittal plane and each half swings open about a hinge line behind the patient as time
  goes from 0 to 1, while the bone and the organs (labels 2 to 5) stay in place: the
  bladder, prostate and rectum are seen in situ between the opened halves of the body.
  Sweep it with
  `mgr render scenes/pelvis_split.yaml --time 0:1:0.05 -o split.mp4`.
nodes:
  pelvis: {type: image.phantom, kind: pelvis, pelvis: {bladder_fill: 0.6}}
  split:
    type: shader.fragment
    file: ../shaders/fragments/warp_split.glsl
    inputs: {labels: pelvis.labels}
    params: {hinge: [0, 110, 0], axis: [0, 0, 1], normal: [1, 0, 0], angle: 0.7, preserve_min: 2, preserve_max: 5}
  organs:
    type: transfer.label_colors
    labels: pelvis.labels
    opacity: 1.0
    colors:
      "1": [0.85, 0.62, 0.50, 0.03]  # the body: a faint skin-coloured haze
      "2": [0.93, 0.90, 0.82, 1.0]    # bone
      "3": [0.95, 0.80, 0.25, 0.35]   # bladder
      "4": [0.35, 0.50, 0.95, 0.8]    # prostate
      "5": [0.65, 0.40, 0.30, 0.8]    # rectum
  classify: {type: shader.fragment, file: ../shaders/fragments/label_color.glsl, inputs: {labels: pelvis.labels, colors: organs}}
  gradient: {type: shader.fragment, file: ../shaders/fragments/gradient.glsl, inputs: {volume: pelvis.intensity}}
  shade:
    type: shader.fragment
    file: ../shaders/fragments/phong.glsl
    inputs: {color: classify.color, gradient: gradient.gradient}
  view: {type: compositor.raycast, volume: pelvis.intensity, color: shade.shaded, position: split.warped, step: 0.5}
output:
  size: [512, 512]
  view: view
  camera: {azimuth: 0, elevation: 35}
