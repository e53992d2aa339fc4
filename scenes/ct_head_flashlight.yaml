# yaml-language-server: $schema=../schemas/editor.schema.json
mgr: 1
doc: >
  The importance flashlight on the unsegmented Cranium CT (docs/importance.md; the seed's
  Fig. 116): a sphere of 35 mm radius in the middle of the skull, its rim softened over 6 mm,
  culls what lies between it and the camera and its own inside -- skin, frontal bone, brain --
  so the skull base and the orbits' inner walls show with no segmentation at all. Soft tissue is
  fainter than in ct_head.yaml, so that the brain does not fill the hole. In `mgr view`, Ctrl+drag moves it and
  Ctrl+wheel scales it. Run tools/fetch-data.sh first.
nodes:
  ct:
    type: image.volume
    file: ../data/cranium/ct.nrrd
    window: {center: 40, width: 400}
  torch:
    type: shape.flashlight
    center: [122, 110, 70]
    radius: 35
    edge: 6
    zoom: 0.2
    interior: cull

  tf:
    type: transfer.function
    points:   # [HU, red, green, blue, opacity per mm]
      - [-1000, 0.0, 0.0, 0.0, 0.0]
      - [-300, 0.75, 0.50, 0.40, 0.0]
      - [-100, 0.85, 0.60, 0.50, 0.015]
      - [150, 0.90, 0.55, 0.45, 0.015]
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
    important: [torch]
output:
  size: [512, 512]
  view: view
  camera: {azimuth: 20, elevation: 20}
