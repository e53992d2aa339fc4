# yaml-language-server: $schema=../schemas/editor.schema.json
mgr: 1
doc: >
  The head atlas view (the seed's §5.1.1, "Netterly"; an analogue of Fig. 4; docs/gallery.md):
  the Cranium CT cut open at the midline and seen from the patient's left, each structure in
  its own appearance, all segmented from the CT by the project's own nodes -- the skull (ivory,
  from a threshold), the brain cavity (a soft pink with a gyral noise texture fixed in the
  world, from a seed inside it), the airway and the paranasal sinuses (pale blue, the air
  inside the face's box), the orbits (yellow: each eye and its fat, grown from the eye's
  centre inside a box round the bony orbit) -- with the cut face lit as a solid cap, and
  importance on the right maxillary sinus, drawn gold and never hidden. View 'coronal'
  (camera 'front') is a coronal section through both orbits; view 'plain' is the midline cut
  with the CT's transfer function alone (the seed's untextured view of the base modality). Run tools/fetch-data.sh first.
nodes:
  ct:
    type: image.volume
    file: ../data/cranium/ct.nrrd
    window: {center: 40, width: 400}
  skull:
    type: image.segment
    source: ct
    threshold: [226, 3071]
    open: 1.0
    component: largest
    label: 1
    color: [0.95, 0.92, 0.84]
  brain:
    type: image.segment
    source: ct
    threshold: [0, 80]
    within: {box: {min: [50, 60, 30], max: [200, 225, 160]}}
    open: 2.0
    component: {seed: [122, 130, 110]}
    label: 2
    color: [0.90, 0.62, 0.62]
  air:
    type: image.segment
    source: ct
    threshold: [-1024, -400]
    within: {box: {min: [85, 45, 5], max: [175, 125, 100]}}
    component: all
    label: 3
    color: [0.55, 0.75, 1.0]
  maxillary:
    type: image.segment
    source: ct
    threshold: [-1024, -400]
    within: {box: {min: [85, 55, 22], max: [116, 95, 52]}}
    close: 1.5
    component: {seed: [107.2, 77.5, 34.5]}
  # The orbits: the eye and the orbital fat (fat to soft tissue) inside a box round each bony
  # orbit, grown from the eye's centre; the opening breaks the thin bridges into the brain
  # through the orbital roof and the optic canal.
  orbit_right:
    type: image.segment
    source: ct
    threshold: [-200, 90]
    within: {box: {min: [76, 44, 45], max: [118, 95, 80]}}
    open: 2.5
    component: {seed: [96, 64, 65]}
    label: 4
    color: [0.98, 0.85, 0.45]
  orbit_left:
    type: image.segment
    source: ct
    threshold: [-200, 90]
    within: {box: {min: [132, 44, 45], max: [174, 95, 80]}}
    open: 2.5
    component: {seed: [153, 64, 65]}
    label: 5
    color: [0.98, 0.85, 0.45]
  maxillary_shape: {type: shape.mesh, labels: maxillary, importance: {rank: 1, interior: keep}}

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

  # Region by region, each structure's own look (the seed's region rules): the segments merged
  # into one label map (later ones win where they overlap), so each sample reads one label.
  regions: {type: image.merge, labels: [brain, skull, air, orbit_right, orbit_left]}
  gyri: {type: texture.procedural, kind: noise, cells: 8, octaves: 3, size: 64, colors: [[0.80, 0.52, 0.52, 1], [0.97, 0.80, 0.76, 1]]}
  look:
    type: shader.rules
    base: classify.color
    labels: regions
    rules:
      - {label: 2, texture: gyri, transform: {scale: 0.02}, opacity: 0.35}   # the brain
      - {label: 1, color: [0.96, 0.93, 0.84, 1], opacity: 0.9}               # the skull
      - {label: 3, color: [0.55, 0.75, 1.0, 1], opacity: 0.25}               # airway and sinuses
      - {label: 4, color: [0.98, 0.82, 0.40, 1], opacity: 0.6}               # the right orbit
      - {label: 5, color: [0.98, 0.82, 0.40, 1], opacity: 0.6}               # the left orbit
  shade:
    type: shader.fragment
    file: ../shaders/fragments/phong.glsl
    inputs: {color: look.color, gradient: ct_gradient.value}
    params: {ambient: 0.3, diffuse: 0.6, specular: 0.2, shininess: 20}
  plain_shade:
    type: shader.fragment
    file: ../shaders/fragments/phong.glsl
    inputs: {color: classify.color, gradient: ct_gradient.value}
    params: {ambient: 0.3, diffuse: 0.6, specular: 0.2, shininess: 20}

  # The important sinus, lit gold; an untextured cut plane to read the CT itself.
  gold: {type: shader.fragment, file: ../shaders/fragments/surface_color.glsl, params: {rgba: [0.95, 0.75, 0.20, 1.0]}}
  gold_lit: {type: shader.fragment, file: ../shaders/fragments/surface_phong.glsl, inputs: {color: gold.color}}
  maxillary_solid: {type: shader.surface, mesh: maxillary_shape, color: gold_lit.shaded}
  midline: {type: shape.plane, point: [128, 0, 0], normal: [1, 0, 0]}   # removes the patient's left, x > 128

  view:
    type: compositor.raycast
    volume: ct
    color: shade.shaded
    step: 0.5
    clip: [midline]
    crop: {min: [54, -10, -10], max: [204, 226, 170]}
    cap: 1.5
    surfaces: [maxillary_solid]
  plain:
    type: compositor.raycast
    volume: ct
    color: plain_shade.shaded
    step: 0.5
    clip: [midline]
    crop: {min: [54, -10, -10], max: [204, 226, 170]}
    cap: 1.5
  # View `coronal` (camera `front`): a coronal section through both orbits, seen from the
  # front: the eyes and their fat (yellow), the nasal cavity and sinuses (blue), the brain.
  through_orbits: {type: shape.plane, orientation: coronal, position: 66, flip: true}   # removes what lies anterior of y = 66
  coronal:
    type: compositor.raycast
    volume: ct
    color: shade.shaded
    step: 0.5
    clip: [through_orbits]
    crop: {min: [54, -10, -10], max: [204, 226, 170]}
    cap: 1.5
    surfaces: [maxillary_solid]
output:
  size: [512, 512]
  view: view
  camera: left
  cameras:
    left: {azimuth: 75, elevation: 10, distance: 430, target: [125, 110, 80]}
    front_left: {azimuth: 40, elevation: 15, distance: 430, target: [125, 110, 80]}
    front: {azimuth: 0, elevation: 10, distance: 380, target: [125, 90, 70]}   # for the view coronal
