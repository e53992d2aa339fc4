# yaml-language-server: $schema=../schemas/editor.schema.json
mgr: 1
doc: >
  Importance (docs/importance.md; the seed's Fig. 106 on the Cranium CT): the head seen from
  behind, with the upper jaw and cheek bones made important. What lies between them and the
  camera -- the back of the skull, the skin -- is culled inside their importance shadow, cast
  from the camera reflected through their centre; their interior is kept, so the bone shows its
  own intensities through the hole, and a contour drawn on top outlines them. View `ranks`
  adds the skull base behind them at rank 2 and a cast shadow from a light above.
  Run tools/fetch-data.sh first.
nodes:
  ct:
    type: image.volume
    file: ../data/cranium/ct.nrrd
    window: {center: 40, width: 400}
  # The important shape: the bone of the maxilla and zygomas, cut from the skull by a box.
  maxilla:
    type: image.segment
    source: ct
    threshold: [226, 3071]
    within: {box: {min: [40, 0, 0], max: [205, 90, 45]}}
    close: 2
    component: largest
  maxilla_shape:
    type: shape.mesh
    labels: maxilla
    importance: {rank: 1, interior: keep, zoom: 0.3}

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
  ct_gradient_volume: {type: image.gradient, source: ct}
  ct_gradient: {type: shader.fragment, file: ../shaders/fragments/sample_vector.glsl, inputs: {volume: ct_gradient_volume}}
  classify: {type: shader.fragment, file: ../shaders/fragments/tf1d.glsl, inputs: {value: ct_value.value, lut: tf}}
  shade:
    type: shader.fragment
    file: ../shaders/fragments/phong.glsl
    inputs: {color: classify.color, gradient: ct_gradient.value}
    params: {ambient: 0.2, diffuse: 0.7, specular: 0.3, shininess: 20}

  # The important bone's outline, seen through whatever is in front (seed Program 19).
  none: {type: shader.fragment, file: ../shaders/fragments/surface_color.glsl, params: {rgba: [0, 0, 0, 0]}}
  outline:
    type: shader.fragment
    file: ../shaders/fragments/surface_contour.glsl
    inputs: {color: none.color}
    params: {line: [0.25, 0.55, 1.0, 1.0], fill: 0, threshold: 0.1}
  maxilla_outline: {type: shader.surface, mesh: maxilla_shape, color: outline.outlined, on_top: true}

  view:
    type: compositor.raycast
    volume: ct
    color: shade.shaded
    step: 0.5
    surfaces: [maxilla_outline]
  plain:
    type: compositor.raycast
    doc: The same without importance, for comparison.
    volume: ct
    color: shade.shaded
    step: 0.5
output:
  size: [512, 512]
  view: view
  camera: {azimuth: 160, elevation: 25}
