# yaml-language-server: $schema=../schemas/editor.schema.json
mgr: 1
doc: >
  Vignette V5, open-field-of-view virtual endoscopy (the seed's §5.3.3, Fig. 142, a mock-up
  there too; docs/gallery.md): the Cranium CT seen from outside, with importance along the
  endoscope's path -- the right nasal passage and the nasopharynx, segmented from the CT's air
  from a seed on the guided tour's path (scenes/guided_tour.yaml), made important so that the
  face in front of it is cut away -- and two proxies never hidden: the probe (a 3 mm endoscope
  tip at the tour's last camera, scenes/meshes/endoscope_tip.obj) and the target, the sphenoid
  sinus. The passage is drawn translucent blue, the probe green, the target gold. What the
  seed adds and this does not: projecting the scope's video frames into the CT (no video here).
  Run tools/fetch-data.sh first.
nodes:
  ct:
    type: image.volume
    file: ../data/cranium/ct.nrrd
    window: {center: 40, width: 400}
  passage:
    type: image.segment
    source: ct
    threshold: [-1024, -500]
    within: {box: {min: [110, 40, 10], max: [140, 102, 42]}}
    component: {seed: [123.5, 59.3, 36]}
  sphenoid:
    type: image.segment
    source: ct
    threshold: [-1024, -400]
    within: {box: {min: [105, 95, 38], max: [150, 125, 64]}}
    close: 1.5
    component: {seed: [126, 102, 48]}
  passage_shape: {type: shape.mesh, labels: passage, importance: {rank: 2, interior: keep}}
  sphenoid_shape: {type: shape.mesh, labels: sphenoid, importance: {rank: 1, interior: keep}}
  probe: {type: shape.mesh, file: meshes/endoscope_tip.obj, importance: {rank: 1, interior: keep}}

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

  blue: {type: shader.fragment, file: ../shaders/fragments/surface_color.glsl, params: {rgba: [0.35, 0.65, 1.0, 1.0]}}
  gold: {type: shader.fragment, file: ../shaders/fragments/surface_color.glsl, params: {rgba: [0.95, 0.75, 0.20, 1.0]}}
  green: {type: shader.fragment, file: ../shaders/fragments/surface_color.glsl, params: {rgba: [0.30, 0.95, 0.40, 1.0]}}
  blue_lit: {type: shader.fragment, file: ../shaders/fragments/surface_phong.glsl, inputs: {color: blue.color}}
  gold_lit: {type: shader.fragment, file: ../shaders/fragments/surface_phong.glsl, inputs: {color: gold.color}}
  green_lit: {type: shader.fragment, file: ../shaders/fragments/surface_phong.glsl, inputs: {color: green.color}}
  passage_surface: {type: shader.surface, mesh: passage_shape, color: blue_lit.shaded, opacity: 0.5}
  sphenoid_surface: {type: shader.surface, mesh: sphenoid_shape, color: gold_lit.shaded}
  probe_surface: {type: shader.surface, mesh: probe, color: green_lit.shaded}

  view:
    type: compositor.raycast
    volume: ct
    color: shade.shaded
    step: 0.5
    crop: {min: [54, -10, -10], max: [204, 226, 170]}
    surfaces: [passage_surface, sphenoid_surface, probe_surface]
output:
  size: [512, 512]
  view: view
  camera: right_front
  cameras:
    right_front: {azimuth: -55, elevation: 10, distance: 420, target: [126, 85, 45]}
    front: {azimuth: 0, elevation: 5, distance: 420, target: [126, 85, 45]}
  paths:
    around:
      doc: Half an orbit from the patient's right to the left, the passage and the proxies always in view.
      frames: 48
      keys:
        - {camera: {azimuth: -90, elevation: 10, distance: 420, target: [126, 85, 45]}}
        - {camera: {azimuth: 90, elevation: 10, distance: 420, target: [126, 85, 45]}}
