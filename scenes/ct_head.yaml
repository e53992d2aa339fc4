# yaml-language-server: $schema=../schemas/editor.schema.json
mgr: 1
doc: >
  The InVesalius cranium CT (int16 HU) ray cast with a skin-and-bone transfer function and
  Blinn-Phong shading; also its bone and skin labels and the skull segmented from the CT.
  Run tools/fetch-data.sh first.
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
  view:
    type: compositor.raycast
    volume: ct
    color: shade.shaded
    step: 0.5
  slices:
    type: compositor.slices
    doc: The seed's reference DVR on the same fragments; render it with --view slices.
    volume: ct
    color: shade.shaded
    planes: 200
output:
  size: [512, 512]
  view: view
  camera: {azimuth: 30, elevation: 10}
