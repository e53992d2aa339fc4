mgr: 1
doc: >
  The speed benchmark of surfaces with the volume (docs/benchmarks.md): scenes/ct_head.yaml's
  ray caster alone ('plain') and with three translucent surfaces ('surfaces'): the skull
  segmented from the CT (marching cubes, over 300 k vertices), and the skin and bone labels'
  surfaces, depth-peeled four deep. Run: mgr bench bench/ct_head_surfaces.yaml --view plain,
  then --view surfaces, in one session.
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
  skull_mesh: {type: shape.mesh, labels: skull}
  skin_mesh: {type: shape.mesh, labels: tissue, label: 1}
  bone_mesh: {type: shape.mesh, labels: tissue, label: 2}
  ivory: {type: shader.fragment, file: ../shaders/fragments/surface_color.glsl, params: {rgba: [0.95, 0.92, 0.84, 1]}}
  peach: {type: shader.fragment, file: ../shaders/fragments/surface_color.glsl, params: {rgba: [0.95, 0.75, 0.65, 1]}}
  ivory_lit: {type: shader.fragment, file: ../shaders/fragments/surface_phong.glsl, inputs: {color: ivory.color}}
  peach_lit: {type: shader.fragment, file: ../shaders/fragments/surface_phong.glsl, inputs: {color: peach.color}}
  skull_layer: {type: shader.surface, mesh: skull_mesh, color: ivory_lit.shaded, opacity: 0.4}
  skin_layer: {type: shader.surface, mesh: skin_mesh, color: peach_lit.shaded, opacity: 0.25}
  bone_layer: {type: shader.surface, mesh: bone_mesh, color: ivory_lit.shaded, opacity: 0.3}
  plain: {type: compositor.raycast, volume: ct, color: shade.shaded, step: 0.5}
  surfaces:
    type: compositor.raycast
    volume: ct
    color: shade.shaded
    step: 0.5
    surfaces: [skull_layer, skin_layer, bone_layer]
    peels: 4
output:
  size: [512, 512]
  view: surfaces
  camera: {azimuth: 30, elevation: 10}
