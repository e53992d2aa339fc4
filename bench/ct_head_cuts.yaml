mgr: 1
doc: >
  The speed benchmark of clipping (docs/benchmarks.md): scenes/ct_head_cut.yaml's ray caster
  plain ('plain') and with its sagittal clip, crop box and two cut planes, coronal and axial
  ('cut'), and the cost alone ('overhead': a clip and a crop box that remove nothing, and the two
  cut planes). Run: mgr bench bench/ct_head_cuts.yaml --view plain, then --view overhead and
  --view cut, in one session.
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

  crown: {type: shape.plane, orientation: axial, position: 60}
  axial_section: {type: shader.plane, plane: crown, volume: ct, color: section_color.color, clipped: false, opacity: 0.8}
  plain: {type: compositor.raycast, volume: ct, color: shade.shaded, step: 0.5}
  # The cost alone: a clip and a crop box that remove nothing, and the two cut planes.
  nowhere: {type: shape.plane, point: [1000, 0, 0], normal: [1, 0, 0]}
  overhead:
    type: compositor.raycast
    volume: ct
    color: shade.shaded
    step: 0.5
    clip: [nowhere]
    crop: {min: [-10, -10, -10], max: [260, 260, 170]}
    surfaces: [section, axial_section]
  cut:
    type: compositor.raycast
    volume: ct
    color: shade.shaded
    step: 0.5
    clip: [midline]
    crop: {min: [54, -10, -10], max: [204, 226, 170]}
    cap: 1.5
    surfaces: [section, axial_section]
output:
  size: [512, 512]
  view: cut
  camera: {azimuth: 55, elevation: 20}
