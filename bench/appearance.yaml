mgr: 1
doc: >
  The speed benchmark of model-guided appearance (docs/appearance.md, the seed's Table 4 row 2:
  regional volume textures): one ray caster over Colin27 (faint tissue, a coronal clip with caps,
  phong), plain ('plain') and with each method added: one world-textured label rule
  ('rules_world'), two model-textured object rules ('rules_model'), scenes/brain_atlas.yaml's
  three rules ('rules_all'), the caps bumped ('bump_caps'), every boundary bumped too
  ('bump_all'), the caps bumped in the caudate's own coordinates ('model_bump'). Run
  bench/appearance.sh, which prints each view's frame time and its ratio to plain's.
nodes:
  t1: {type: image.volume, file: ../data/mricron/ch2better.nii.gz}
  aal:
    type: image.labels
    file: ../data/mricron/aal.nii.gz
    table: ../data/mricron/aal.nii.txt
  brain_tf:
    type: transfer.function
    points:   # [value, red, green, blue, opacity per mm]
      - [0, 0.0, 0.0, 0.0, 0.0]
      - [25, 0.0, 0.0, 0.0, 0.0]
      - [55, 0.55, 0.45, 0.40, 0.001]
      - [85, 0.90, 0.80, 0.70, 0.003]
      - [130, 1.00, 0.95, 0.90, 0.006]
  t1_value: {type: shader.fragment, file: ../shaders/fragments/sample.glsl, inputs: {volume: t1}}
  t1_gradient_volume: {type: image.gradient, source: t1}
  t1_gradient: {type: shader.fragment, file: ../shaders/fragments/sample_vector.glsl, inputs: {volume: t1_gradient_volume}}
  tissue: {type: shader.fragment, file: ../shaders/fragments/tf1d.glsl, inputs: {value: t1_value.value, lut: brain_tf}}

  caudate: {type: shape.medial, fit: {labels: aal, label: 71, kind: tube}}
  putamen: {type: shape.medial, fit: {labels: aal, label: 73, kind: slab}}
  catalog: {type: catalog.scene, shapes: [caudate, putamen], reference: aal}
  muscle: {type: texture.procedural, kind: fibres, cells: 8, colors: [[0.45, 0.12, 0.10, 1], [0.95, 0.55, 0.45, 1]]}
  layers: {type: texture.procedural, kind: bands, cells: 3, colors: [[0.55, 0.35, 0.10, 1], [1.0, 0.85, 0.45, 1]]}
  lobules: {type: texture.procedural, kind: blobs, cells: 5, colors: [[0.35, 0.45, 0.75, 1], [0.80, 0.88, 1.0, 1]]}
  grain: {type: texture.procedural, kind: noise, cells: 6, octaves: 2, size: 48}

  world_rule:
    type: shader.rules
    base: tissue.color
    labels: aal
    rules:
      - {label: 77, texture: lobules, transform: {scale: 0.04}, opacity: 1.0}
  model_rules:
    type: shader.rules
    base: tissue.color
    x2u: catalog.x2u
    rules:
      - {object: 1, texture: muscle, mapping: model, transform: {scale: [1, 2, 1]}, opacity: 1.0}
      - {object: 2, texture: layers, mapping: model, opacity: 1.0}
  all_rules:
    type: shader.rules
    base: tissue.color
    x2u: catalog.x2u
    labels: aal
    rules:
      - {object: 1, texture: muscle, mapping: model, transform: {scale: [1, 2, 1]}, opacity: 1.0}
      - {object: 2, texture: layers, mapping: model, opacity: 1.0}
      - {label: 77, texture: lobules, transform: {scale: 0.04}, opacity: 1.0}

  caps_relief:
    type: shader.fragment
    file: ../shaders/fragments/bump.glsl
    inputs: {gradient: t1_gradient.value, solid: grain}
    params: {transform: {scale: 0.08}, strength: 4, boundaries: false}
  all_relief:
    type: shader.fragment
    file: ../shaders/fragments/bump.glsl
    inputs: {gradient: t1_gradient.value, solid: grain}
    params: {transform: {scale: 0.08}, strength: 4}
  model_relief:
    type: shader.fragment
    file: ../shaders/fragments/model_bump.glsl
    inputs: {gradient: t1_gradient.value, solid: muscle, x2u: catalog.x2u}
    params: {object: 1, transform: {scale: [1, 2, 1]}, strength: 4}

  # Part 2: colour transfer (two objects, the painted atlas through a catalog of the same
  # models: the cost does not depend on whose catalog it is) and an image swap (label 77).
  painted: {type: image.colorize, volume: t1, labels: aal, window: {center: 70, width: 110}, strength: 0.75}
  transfer_rules:
    type: shader.rules
    base: tissue.color
    x2u: catalog
    rules:
      - {object: 1, source: {catalog: catalog, volume: painted}, opacity: 1.0}
      - {object: 2, source: {catalog: catalog, volume: painted}, opacity: 1.0}
  swap_rules:
    type: shader.rules
    base: tissue.color
    labels: aal
    rules:
      - {label: 77, image: {volume: painted}, opacity: 1.0}
  transfer_lit: {type: shader.fragment, file: ../shaders/fragments/phong.glsl, inputs: {color: transfer_rules.color, gradient: t1_gradient.value}, params: {min_gradient: 20}}
  swap_lit: {type: shader.fragment, file: ../shaders/fragments/phong.glsl, inputs: {color: swap_rules.color, gradient: t1_gradient.value}, params: {min_gradient: 20}}
  plain_lit: {type: shader.fragment, file: ../shaders/fragments/phong.glsl, inputs: {color: tissue.color, gradient: t1_gradient.value}, params: {min_gradient: 20}}
  world_lit: {type: shader.fragment, file: ../shaders/fragments/phong.glsl, inputs: {color: world_rule.color, gradient: t1_gradient.value}, params: {min_gradient: 20}}
  model_lit: {type: shader.fragment, file: ../shaders/fragments/phong.glsl, inputs: {color: model_rules.color, gradient: t1_gradient.value}, params: {min_gradient: 20}}
  all_lit: {type: shader.fragment, file: ../shaders/fragments/phong.glsl, inputs: {color: all_rules.color, gradient: t1_gradient.value}, params: {min_gradient: 20}}
  caps_lit:
    type: shader.fragment
    file: ../shaders/fragments/phong.glsl
    inputs: {color: tissue.color, gradient: caps_relief.bumped_gradient, cut_normal: caps_relief.bumped_cut_normal}
    params: {min_gradient: 20}
  bumped_lit:
    type: shader.fragment
    file: ../shaders/fragments/phong.glsl
    inputs: {color: tissue.color, gradient: all_relief.bumped_gradient, cut_normal: all_relief.bumped_cut_normal}
    params: {min_gradient: 20}
  model_bump_lit:
    type: shader.fragment
    file: ../shaders/fragments/phong.glsl
    inputs: {color: tissue.color, gradient: model_relief.bumped_gradient, cut_normal: model_relief.bumped_cut_normal}
    params: {min_gradient: 20}

  front: {type: shape.plane, orientation: coronal, position: 2, flip: true}
  plain: {type: compositor.raycast, volume: t1, color: plain_lit.shaded, step: 0.5, clip: [front], cap: 1.5}
  rules_world: {type: compositor.raycast, volume: t1, color: world_lit.shaded, step: 0.5, clip: [front], cap: 1.5}
  rules_model: {type: compositor.raycast, volume: t1, color: model_lit.shaded, step: 0.5, clip: [front], cap: 1.5}
  rules_all: {type: compositor.raycast, volume: t1, color: all_lit.shaded, step: 0.5, clip: [front], cap: 1.5}
  bump_caps: {type: compositor.raycast, volume: t1, color: caps_lit.shaded, step: 0.5, clip: [front], cap: 1.5}
  bump_all: {type: compositor.raycast, volume: t1, color: bumped_lit.shaded, step: 0.5, clip: [front], cap: 1.5}
  model_bump: {type: compositor.raycast, volume: t1, color: model_bump_lit.shaded, step: 0.5, clip: [front], cap: 1.5}
  transfer: {type: compositor.raycast, volume: t1, color: transfer_lit.shaded, step: 0.5, clip: [front], cap: 1.5}
  swap: {type: compositor.raycast, volume: t1, color: swap_lit.shaded, step: 0.5, clip: [front], cap: 1.5}
output:
  size: [512, 512]
  view: plain
  camera: {azimuth: 25, elevation: 20, distance: 150, target: [16, 2, 6]}
