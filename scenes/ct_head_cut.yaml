# yaml-language-server: $schema=../schemas/editor.schema.json
mgr: 1
doc: >
  The CT head cut open as the seed draws it (issue: planes and clipping): a sagittal plane
  removes the patient's left half, and the cut face of skull, brain and skin is lit as a solid
  cap; a coronal cut plane through the ears stands in the removed half and shows the CT itself
  in a bone window, composited at its depth with the volume. A crop box removes the head holder
  (the curved shell behind and beside the head, which the skin label takes in). Run
  tools/fetch-data.sh first.
nodes:
  ct:
    type: image.volume
    file: ../data/cranium/ct.nrrd
    window: {center: 40, width: 400}
  tissue:
    type: image.labels
    file: ../data/cranium/labels.nrrd
    table: ../data/cranium/labels.txt
  skull:
    type: image.segment
    source: ct
    threshold: [226, 3071]
    open: 1.0
    component: largest
    name: skull
    color: [0.95, 0.92, 0.84]

  tf:
    type: transfer.function
    points:   # [HU, red, green, blue, opacity per mm]
      - [-1000, 0.0, 0.0, 0.0, 0.0]
      - [-300, 0.75, 0.50, 0.40, 0.0]
      - [-100, 0.85, 0.60, 0.50, 0.05]
      - [150, 0.90, 0.55, 0.45, 0.05]
      - [250, 0.95, 0.90, 0.80, 0.40]
      - [1500, 1.00, 1.00, 0.95, 0.95]
  ct_value: {type: shader.fragment, file: ../shaders/fragments/sample.glsl, inputs: {volume: ct}}
  # The gradient precomputed (one fetch per sample) renders 24 % faster here than computing it
  # per sample (six fetches); docs/rendering.md. Swap in gradient.glsl on ct to compare.
  ct_gradient_volume: {type: image.gradient, source: ct}
  ct_gradient: {type: shader.fragment, file: ../shaders/fragments/sample_vector.glsl, inputs: {volume: ct_gradient_volume}}
  classify: {type: shader.fragment, file: ../shaders/fragments/tf1d.glsl, inputs: {value: ct_value.value, lut: tf}}
  shade:
    type: shader.fragment
    file: ../shaders/fragments/phong.glsl
    inputs: {color: classify.color, gradient: ct_gradient.value}
    params: {ambient: 0.2, diffuse: 0.7, specular: 0.3, shininess: 20}  # as the VTK benchmark peer

  # Where to cut: x grows toward the patient's left, y toward the back (LPS, mm).
  midline: {type: shape.plane, point: [122, 0, 0], normal: [1, 0, 0]}           # removes x > 122
  ears: {type: shape.plane, orientation: coronal, position: 125}

  # The coronal cut plane: the CT in a bone window (level 300, width 1800) in grey; air clear.
  bone_window:
    type: transfer.function
    points:   # [HU, red, green, blue, opacity of the plane]
      - [-1000, 0.0, 0.0, 0.0, 0.0]
      - [-450, 0.0, 0.0, 0.0, 0.0]
      - [-400, 0.11, 0.11, 0.11, 1.0]
      - [1200, 1.0, 1.0, 1.0, 1.0]
  section_color: {type: shader.fragment, file: ../shaders/fragments/tf1d.glsl, inputs: {value: ct_value.value, lut: bone_window}}
  section: {type: shader.plane, plane: ears, volume: ct, color: section_color.color, clipped: false}

  # The same coronal section as a 2D slice view (mgr render --view coronal_section): the CT in
  # a soft-tissue window, opaque grey, with the bone label's outline in yellow; the viewer shows
  # the world point under the cursor.
  soft_window: {type: shader.fragment, file: ../shaders/fragments/window.glsl, inputs: {value: ct_value.value}, params: {center: 40, width: 400}}
  soft_gray: {type: shader.fragment, file: ../shaders/fragments/grayscale.glsl, inputs: {level: soft_window.windowed}, params: {opacity: 1.0, ramp: false}}
  bone_outline:
    type: shader.fragment
    file: ../shaders/fragments/label_outline.glsl
    inputs: {color: soft_gray.color, labels: tissue}
    params: {label: 2, width: 0.6}
  coronal_section: {type: compositor.slice_view, volume: ct, plane: ears, color: bone_outline.outlined}

  # Slicer's four-up (mgr view scenes/ct_head_cut.yaml --view four_up): the 3D view, axial,
  # coronal and sagittal slices. Dragging up or down in the coronal slice moves the plane 'ears',
  # and with it the cut plane in the 3D view.
  axial_section: {type: compositor.slice_view, volume: ct, orientation: axial, location: 60, color: bone_outline.outlined}
  sagittal_section: {type: compositor.slice_view, volume: ct, orientation: sagittal, location: 122, color: bone_outline.outlined}
  four_up: {type: compositor.tiles, views: [view, axial_section, coronal_section, sagittal_section]}

  view:
    type: compositor.raycast
    volume: ct
    color: shade.shaded
    step: 0.5
    clip: [midline]
    crop: {min: [54, -10, -10], max: [204, 226, 170]}
    cap: 1.5
    surfaces: [section]
output:
  size: [512, 512]
  view: view
  camera: {azimuth: 55, elevation: 20}
