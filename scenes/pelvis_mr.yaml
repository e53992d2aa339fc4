# yaml-language-server: $schema=../schemas/editor.schema.json
mgr: 1
doc: >
  Another modality inside a label (the seed's Program 28 and Fig. 60; vignette V1's CT/MR
  hybrid): the analytic pelvis's CT, where the prostate (45 HU) hardly stands out from the
  muscle around it (40 HU), with its MR-like image swapped in inside the prostate label and
  tinted red. Left: the pelvis ray cast, organs in their colours, cut open by a sagittal clip;
  right: an axial soft-tissue slice through the prostate, the MR inside its label. The view
  `plain` is the same slice without the swap. The MR is a second image of the same phantom
  (image.phantom's `mr` output: registered, with its own contrast and noise).
nodes:
  pelvis: {type: image.phantom, kind: pelvis, noise: 12}
  ct: {type: shader.fragment, file: ../shaders/fragments/sample.glsl, inputs: {volume: pelvis.intensity}}
  gradient: {type: shader.fragment, file: ../shaders/fragments/gradient.glsl, inputs: {volume: pelvis.intensity}}

  # The 3D view: organs in their colours, the prostate's colour from the MR.
  organs:
    type: transfer.label_colors
    labels: pelvis.labels
    opacity: 1.0
    hide: [1]   # the body: see into it
    colors:
      "2": [0.93, 0.90, 0.82, 1.0]    # bone
      "3": [0.95, 0.80, 0.25, 0.08]   # bladder
      "4": [0.35, 0.50, 0.95, 1.0]    # prostate
      "5": [0.65, 0.40, 0.30, 0.2]    # rectum
  classify: {type: shader.fragment, file: ../shaders/fragments/label_color.glsl, inputs: {labels: pelvis.labels, colors: organs}}
  mr_inside:
    type: shader.rules
    base: classify.color
    labels: pelvis.labels
    rules:
      - label: 4     # the prostate: its MR, red-tinted
        image: {volume: pelvis.mr, window: {center: 500, width: 700}, tint: [1.0, 0.45, 0.4]}
  shade:
    type: shader.fragment
    file: ../shaders/fragments/phong.glsl
    inputs: {color: mr_inside.color, gradient: gradient.gradient}
  clip: {type: shape.plane, point: [0, 0, 0], normal: [-1, 0, 0]}
  view: {type: compositor.raycast, volume: pelvis.intensity, color: shade.shaded, clip: [clip], step: 0.5}

  # The axial slice through the prostate: the CT in a soft-tissue window, the MR inside the label.
  window: {type: shader.fragment, file: ../shaders/fragments/window.glsl, inputs: {value: ct.value}, params: {center: 40, width: 400}}
  grey: {type: shader.fragment, file: ../shaders/fragments/grayscale.glsl, inputs: {level: window.windowed}, params: {opacity: 1.0, ramp: false}}
  swapped:
    type: shader.rules
    base: grey.color
    labels: pelvis.labels
    rules:
      - label: 4
        image: {volume: pelvis.mr, window: {center: 500, width: 700}, tint: [1.0, 0.45, 0.4]}
  axial: {type: compositor.slice_view, volume: pelvis.intensity, orientation: axial, location: -48, color: swapped.color}
  plain: {type: compositor.slice_view, volume: pelvis.intensity, orientation: axial, location: -48, color: grey.color}
  both: {type: compositor.tiles, views: [view, axial], columns: 2}
output:
  size: [768, 384]
  view: both
  camera: {azimuth: -60, elevation: 15}
