# yaml-language-server: $schema=../schemas/editor.schema.json
mgr: 1
doc: >
  Vignette V4, the guided tour (the seed's §5.3.2, Fig. 141; docs/gallery.md): a virtual
  endoscope flies through the right nasal passage of the Cranium CT into the nasopharynx, with
  "beyond the wall" targets segmented from the CT by the project's own nodes -- the sphenoid
  sinus (behind the nasopharynx's roof, the transsphenoidal route to the pituitary) and the
  right maxillary sinus (lateral to the passage). Three levels of virtualisation side by side,
  as the seed lists them: 'virtual', the endoscopic rendering alone; 'labelled', the targets'
  outlines drawn through the wall; 'hidden', the targets shown as objects, the wall in front of
  them cut away by importance. There is no endoscope video here, so the seed's "camera only"
  and "camera + ..." levels have the virtual view in the camera's place. Render the tour with
  `mgr render scenes/guided_tour.yaml --path tour -o tour.mp4`. Run tools/fetch-data.sh first.
nodes:
  ct:
    type: image.volume
    file: ../data/cranium/ct.nrrd
    window: {center: 40, width: 400}

  # The targets: air cells found from a seed inside each, kept inside a box so that the ostia
  # (a voxel or two wide) do not join them to the nasal cavity.
  sphenoid:
    type: image.segment
    source: ct
    threshold: [-1024, -400]
    within: {box: {min: [105, 95, 38], max: [150, 125, 64]}}
    close: 1.5
    component: {seed: [126, 102, 48]}
    color: [0.95, 0.75, 0.20]
  maxillary:
    type: image.segment
    source: ct
    threshold: [-1024, -400]
    within: {box: {min: [85, 55, 22], max: [116, 95, 52]}}
    close: 1.5
    component: {seed: [107.2, 77.5, 34.5]}
    color: [0.30, 0.70, 1.00]
  sphenoid_shape: {type: shape.mesh, labels: sphenoid, importance: {rank: 1, interior: keep, zoom: -8}}
  maxillary_shape: {type: shape.mesh, labels: maxillary, importance: {rank: 1, interior: keep, zoom: -8}}
  sphenoid_plain: {type: shape.mesh, labels: sphenoid}
  maxillary_plain: {type: shape.mesh, labels: maxillary}

  # An endoscopic transfer function: the air-mucosa boundary as an opaque pink wall, bone
  # paler where the wall is thin.
  tf:
    type: transfer.function
    points:   # [HU, red, green, blue, opacity per mm]
      - [-1000, 0.0, 0.0, 0.0, 0.0]
      - [-600, 0.85, 0.45, 0.42, 0.0]
      - [-350, 0.90, 0.52, 0.48, 0.9]
      - [100, 0.92, 0.60, 0.55, 0.9]
      - [400, 0.98, 0.92, 0.82, 1.0]
  ct_value: {type: shader.fragment, file: ../shaders/fragments/sample.glsl, inputs: {volume: ct}}
  ct_gradient_volume: {type: image.gradient, source: ct}
  ct_gradient: {type: shader.fragment, file: ../shaders/fragments/sample_vector.glsl, inputs: {volume: ct_gradient_volume}}
  classify: {type: shader.fragment, file: ../shaders/fragments/tf1d.glsl, inputs: {value: ct_value.value, lut: tf}}
  shade:
    type: shader.fragment
    file: ../shaders/fragments/phong.glsl
    inputs: {color: classify.color, gradient: ct_gradient.value}
    params: {ambient: 0.35, diffuse: 0.6, specular: 0.25, shininess: 30}

  # Labels: the targets' outlines over everything; hidden objects: the targets lit.
  none: {type: shader.fragment, file: ../shaders/fragments/surface_color.glsl, params: {rgba: [0, 0, 0, 0]}}
  outline:
    type: shader.fragment
    file: ../shaders/fragments/surface_contour.glsl
    inputs: {color: none.color}
    params: {line: [0.2, 1.0, 0.4, 1.0], fill: 0, threshold: 0.25}
  sphenoid_outline: {type: shader.surface, mesh: sphenoid_plain, color: outline.outlined, on_top: true}
  maxillary_outline: {type: shader.surface, mesh: maxillary_plain, color: outline.outlined, on_top: true}
  gold: {type: shader.fragment, file: ../shaders/fragments/surface_color.glsl, params: {rgba: [0.95, 0.75, 0.20, 1.0]}}
  blue: {type: shader.fragment, file: ../shaders/fragments/surface_color.glsl, params: {rgba: [0.30, 0.70, 1.00, 1.0]}}
  gold_lit: {type: shader.fragment, file: ../shaders/fragments/surface_phong.glsl, inputs: {color: gold.color}}
  blue_lit: {type: shader.fragment, file: ../shaders/fragments/surface_phong.glsl, inputs: {color: blue.color}}
  sphenoid_solid: {type: shader.surface, mesh: sphenoid_shape, color: gold_lit.shaded}
  maxillary_solid: {type: shader.surface, mesh: maxillary_shape, color: blue_lit.shaded}

  # The crop box removes the head holder (the curved shell behind the head), for the outside view.
  virtual: {type: compositor.raycast, volume: ct, color: shade.shaded, step: 0.5, crop: {min: [54, -10, -10], max: [204, 226, 170]}}
  labelled:
    type: compositor.raycast
    volume: ct
    color: shade.shaded
    step: 0.5
    crop: {min: [54, -10, -10], max: [204, 226, 170]}
    surfaces: [sphenoid_outline, maxillary_outline]
  hidden:
    type: compositor.raycast
    volume: ct
    color: shade.shaded
    step: 0.5
    crop: {min: [54, -10, -10], max: [204, 226, 170]}
    surfaces: [sphenoid_solid, maxillary_solid, sphenoid_outline, maxillary_outline]
  levels: {type: compositor.tiles, views: [virtual, labelled, hidden], columns: 3}
output:
  size: [960, 320]
  view: levels
  camera: nasopharynx
  cameras:
    # In the right nostril, looking back along the passage.
    nostril: {position: [120.6, 37.3, 36], look_at: [123.5, 51.7, 36], fov: 75}
    # In the nasopharynx, looking up at its roof: the sphenoid sinus lies behind it.
    nasopharynx: {position: [132.8, 97, 21.3], look_at: [124, 101, 48], up: [0, -1, 0], fov: 75}
    # From outside: the head from the right, the targets through the skin.
    outside: {azimuth: -70, elevation: 15, fov: 30, distance: 300, target: [126, 90, 40]}
  paths:
    tour:
      doc: >
        Nostril to nasopharynx along the right nasal passage: the keys are points of the
        passage's centre line, found in the CT's air (HU < -500) by a shortest path weighted
        toward the middle of the passage; then a look up at the sphenoid.
      frames: 72
      keys:
        - {camera: nostril}
        - {camera: {position: [123.5, 51.7, 36], look_at: [124.4, 66.8, 35.7], fov: 75}}
        - {camera: {position: [124.4, 66.8, 35.7], look_at: [122.5, 80.4, 31.5], fov: 75}}
        - {camera: {position: [122.5, 80.4, 31.5], look_at: [121.5, 92.2, 24.5], fov: 75}}
        - {camera: {position: [121.5, 92.2, 24.5], look_at: [132.8, 97, 21.3], fov: 75}}
        - {camera: {position: [128, 97, 22], look_at: [136, 104, 16], fov: 75}}
        - {camera: nasopharynx}
