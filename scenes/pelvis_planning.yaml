# yaml-language-server: $schema=../schemas/editor.schema.json
mgr: 1
doc: >
  Radiotherapy planning over time on the analytic pelvis (the seed's planning vignettes,
  Programs 15 and 27): the bladder fills from a quarter to full as time goes from 0 to 1,
  pulled along the phantom's own displacement field, while the prostate dose stays where the
  plan put it (sampled at the unwarped point). Left: the ray-cast pelvis; right: a sagittal
  slice through the bladder and prostate with isodose lines at 20, 50, 70 and 76 Gy. The
  phantom's transform is the rigid-error control (--set pelvis.transform.translate=[0,0,8]
  moves the patient 8 mm up against the plan). Sweep it with
  `mgr render scenes/pelvis_planning.yaml --time 0:1:0.05 -o sweep.mp4`. View `under_error`
  (vignette V2, docs/gallery.md) makes the prostate important and outlines it, to see whether
  the fixed dose still covers it under a set-up error; view `regions` clips the body, bone
  and bladder in front of the prostate, and only them, to show the dose on the cut tissue.
nodes:
  pelvis:
    type: image.phantom
    kind: pelvis
    pelvis: {bladder_fill: 0.25, fill_to: 1.0}
    displacement: {convention: pull}
    # The rigid-error control: a set-up error moves the patient (CT, organs, filling); the
    # dose and its isodose lines stay where the plan put them.
    transform: {translate: [0, 0, 0], rotate: [0, 0, 0]}
  filling: {type: image.field, volume: pelvis.displacement}
  pull: {type: shader.fragment, file: ../shaders/fragments/warp_pull.glsl, inputs: {field: filling}}

  # The anatomy, read where the warp says: organs in their colours, shaded by the CT's gradient.
  organs:
    type: transfer.label_colors
    labels: pelvis.labels
    opacity: 1.0
    hide: [1]   # the body: see into it
    colors:
      "2": [0.93, 0.90, 0.82, 1.0]    # bone
      "3": [0.95, 0.80, 0.25, 0.08]   # bladder
      "4": [0.35, 0.50, 0.95, 0.5]    # prostate
      "5": [0.65, 0.40, 0.30, 0.2]    # rectum
  ct: {type: shader.fragment, file: ../shaders/fragments/sample.glsl, inputs: {volume: pelvis.intensity}}
  gradient: {type: shader.fragment, file: ../shaders/fragments/gradient.glsl, inputs: {volume: pelvis.intensity}}
  classify: {type: shader.fragment, file: ../shaders/fragments/label_color.glsl, inputs: {labels: pelvis.labels, colors: organs}}
  # The dose: read at the unwarped point, fixed in world.
  fixed: {type: shader.fragment, file: ../shaders/fragments/unwarped.glsl}
  dose: {type: shader.fragment, file: ../shaders/fragments/sample.glsl, inputs: {volume: pelvis.dose, position: fixed.position}}
  overlay:
    type: shader.fragment
    file: ../shaders/fragments/dose_overlay.glsl
    inputs: {color: classify.color, dose: dose.value}
    params: {threshold: 50, maximum: 78, opacity: 0.08}
  shade:
    type: shader.fragment
    file: ../shaders/fragments/phong.glsl
    inputs: {color: overlay.tinted, gradient: gradient.gradient}
  view: {type: compositor.raycast, volume: pelvis.intensity, color: shade.shaded, position: pull.warped, step: 0.5}
  # View `under_error` (the seed's Fig. 136): the prostate made important, so that the bladder
  # and bone in front never hide it, and outlined on top; what it shows under a set-up error
  # is whether the fixed dose (red) still covers it: with --set pelvis.transform.translate=[12,0,0]
  # (a 12 mm shift, beyond the 7 mm margin) its left side turns blue, cold.
  prostate_shape: {type: shape.mesh, labels: pelvis.labels, label: 4, importance: {rank: 1, interior: keep}}
  none: {type: shader.fragment, file: ../shaders/fragments/surface_color.glsl, params: {rgba: [0, 0, 0, 0]}}
  outline:
    type: shader.fragment
    file: ../shaders/fragments/surface_contour.glsl
    inputs: {color: none.color}
    params: {line: [0.30, 0.55, 1.0, 1.0], fill: 0, threshold: 0.2}
  prostate_outline: {type: shader.surface, mesh: prostate_shape, color: outline.outlined, on_top: true}
  under_error:
    type: compositor.raycast
    volume: pelvis.intensity
    color: shade.shaded
    position: pull.warped
    step: 0.5
    important: [prostate_shape]
    surfaces: [prostate_outline]

  # View `regions` (Fig. 136, bottom right: clipping that shows the dose on unsegmented
  # tissue): the body is drawn as soft tissue now, and a coronal plane through the prostate
  # cuts away the body and the bladder in front of it only (region_clip: a clip for some
  # regions); the prostate, rectum and bone stay whole, and the cut face of the body, lit flat
  # by its caps, shows where the fixed dose falls on tissue no one segmented.
  tissue:
    type: transfer.label_colors
    labels: pelvis.labels
    opacity: 1.0
    colors:
      "1": [0.80, 0.62, 0.52, 0.35]   # the body: soft tissue, unsegmented
      "2": [0.93, 0.90, 0.82, 1.0]
      "3": [0.95, 0.80, 0.25, 0.08]
      "4": [0.35, 0.50, 0.95, 0.5]
      "5": [0.65, 0.40, 0.30, 0.2]
  classify_all: {type: shader.fragment, file: ../shaders/fragments/label_color.glsl, inputs: {labels: pelvis.labels, colors: tissue}}
  overlay_all:
    type: shader.fragment
    file: ../shaders/fragments/dose_overlay.glsl
    inputs: {color: classify_all.color, dose: dose.value}
    params: {threshold: 20, maximum: 78, opacity: 0.08}
  lines_all:
    type: shader.fragment
    file: ../shaders/fragments/isodose.glsl
    inputs: {color: overlay_all.tinted, dose: pelvis.dose, position: fixed.position}
    params: {levels: [20, 50, 0, 0], width: 1.5}
  front_cut: {type: shape.plane, orientation: coronal, position: -40, flip: true}   # removes what lies anterior of y = -40
  open:
    type: shader.fragment
    file: ../shaders/fragments/region_clip.glsl
    inputs: {color: lines_all.lined, labels: pelvis.labels, plane: front_cut}
    params: {regions: [1, 2, 3, 0], cap: 2}
  shade_open:
    type: shader.fragment
    file: ../shaders/fragments/phong.glsl
    inputs: {color: open.clipped, gradient: gradient.gradient, cut_normal: open.cap_normal}
  regions: {type: compositor.raycast, volume: pelvis.intensity, color: shade_open.shaded, position: pull.warped, step: 0.5}

  # The sagittal slice: soft-tissue window, isodose lines over it (fixed in world).
  window: {type: shader.fragment, file: ../shaders/fragments/window.glsl, inputs: {value: ct.value}, params: {center: 40, width: 400}}
  grey: {type: shader.fragment, file: ../shaders/fragments/grayscale.glsl, inputs: {level: window.windowed}, params: {opacity: 1.0, ramp: false}}
  isodose:
    type: shader.fragment
    file: ../shaders/fragments/isodose.glsl
    inputs: {color: grey.color, dose: pelvis.dose, position: fixed.position}
    params: {levels: [20, 50, 70, 76], width: 1.2}
  sagittal: {type: compositor.slice_view, volume: pelvis.intensity, orientation: sagittal, location: 0, color: isodose.lined, position: pull.warped}
  both: {type: compositor.tiles, views: [view, sagittal], columns: 2}
output:
  size: [768, 384]
  view: both
  camera: {azimuth: -60, elevation: 15}
  cameras:
    close: {azimuth: -20, elevation: 10, distance: 420, target: [0, -40, -40]}   # for under_error
