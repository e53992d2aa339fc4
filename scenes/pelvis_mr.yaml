# yaml-language-server: $schema=../schemas/editor.schema.json
mgr: 1
doc: >
  Another modality inside a label (the seed's Program 28 and Fig. 60; vignette V1's CT/MR
  hybrid): the analytic pelvis's CT, where the prostate (45 HU) hardly stands out from the
  muscle around it (40 HU), with its MR-like image swapped in inside the prostate label and
  tinted red. The working slice is placed from the bladder's model coordinates (the seed's
  V1, L5904-5913): a medial model is fitted to the bladder, and `shape.plane closest_to` puts
  the plane across it where its boundary comes closest to the prostate, turned to hold both
  closest points; it follows the organs when they move. Left: the pelvis ray cast, organs in
  their colours, the working slice drawn in it (CT, the MR inside the prostate) and the bone
  on the camera's side of it cut away (region_clip), the organs in front whole; right: the working slice as a 2D soft-tissue view. The view `plain` is
  the same slice without the swap, `mr_slice` the MR over the whole slice, `axial` the fixed
  axial slice through the prostate. The MR
  is a second image of the same phantom (image.phantom's `mr` output: registered, with its
  own contrast and noise).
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
  # The bone on the camera's side of the working slice is cut away (region_clip: a clip for
  # the bone only), so that the slice is seen between the organs in front of it.
  open:
    type: shader.fragment
    file: ../shaders/fragments/region_clip.glsl
    inputs: {color: mr_inside.color, labels: pelvis.labels, plane: working}
    params: {regions: [2, 0, 0, 0], cap: 1.5}
  shade:
    type: shader.fragment
    file: ../shaders/fragments/phong.glsl
    inputs: {color: open.clipped, gradient: gradient.gradient, cut_normal: open.cap_normal}
  # The working slice, placed from the bladder's model coordinates toward the prostate.
  bladder: {type: shape.medial, fit: {labels: pelvis.labels, label: 3, kind: slab, grid: [10, 6]}}   # fold-free here
  prostate: {type: shape.mesh, labels: pelvis.labels, label: 4}
  working: {type: shape.plane, model: bladder.medial, closest_to: prostate}
  slice_in_3d: {type: shader.plane, plane: working, volume: pelvis.intensity, color: swapped.color, clipped: false}
  view: {type: compositor.raycast, volume: pelvis.intensity, color: shade.shaded, surfaces: [slice_in_3d], step: 0.5}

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
  slice: {type: compositor.slice_view, volume: pelvis.intensity, plane: working, color: swapped.color}
  plain: {type: compositor.slice_view, volume: pelvis.intensity, plane: working, color: grey.color}
  axial: {type: compositor.slice_view, volume: pelvis.intensity, orientation: axial, location: -48, color: swapped.color}
  # View `mr_slice`: the MR over the whole working slice, for when the CT cannot be trusted on
  # it (the seed's fiducial artifacts, L5936-5941).
  mr: {type: shader.fragment, file: ../shaders/fragments/sample.glsl, inputs: {volume: pelvis.mr}}
  mr_window: {type: shader.fragment, file: ../shaders/fragments/window.glsl, inputs: {value: mr.value}, params: {center: 450, width: 900}}
  mr_grey: {type: shader.fragment, file: ../shaders/fragments/grayscale.glsl, inputs: {level: mr_window.windowed}, params: {opacity: 1.0, ramp: false}}
  mr_slice: {type: compositor.slice_view, volume: pelvis.intensity, plane: working, color: mr_grey.color}
  both: {type: compositor.tiles, views: [view, slice], columns: 2}
output:
  size: [768, 384]
  view: both
  camera: {azimuth: 60, elevation: 15, distance: 450, target: [0, -40, -30]}
