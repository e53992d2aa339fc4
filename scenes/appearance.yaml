# yaml-language-server: $schema=../schemas/editor.schema.json
mgr: 1
doc: >
  The seed's appearance methods one view each (docs/appearance.md; mgr render --view NAME), on
  Colin27's T1 (mricron-data's ch2better) and the AAL atlas: 'world', a world-mapped texture in
  the thalami (Fig. 61); 'scale', the same at two scales (Fig. 70); 'strokes', pen strokes along
  u on the caudate's surface, in model space (Fig. 71); 'bump', the putamen's surface diffuse and
  bumped (Fig. 76); 'synthesis', solid textures synthesized from scikit-image's brick and gravel
  exemplars and the two blended (Fig. 82); 'solid', a synthesized texture in the putamen's own
  coordinates on an axial slice and on its surface (Fig. 84). Run tools/fetch-data.sh first.
nodes:
  t1: {type: image.volume, file: ../data/mricron/ch2better.nii.gz}
  aal:
    type: image.labels
    file: ../data/mricron/aal.nii.gz
    table: ../data/mricron/aal.nii.txt

  # The slices' base: the T1 in grey, opaque.
  t1_value: {type: shader.fragment, file: ../shaders/fragments/sample.glsl, inputs: {volume: t1}}
  t1_window: {type: shader.fragment, file: ../shaders/fragments/window.glsl, inputs: {value: t1_value.value}, params: {center: 70, width: 110}}
  t1_gray: {type: shader.fragment, file: ../shaders/fragments/grayscale.glsl, inputs: {level: t1_window.windowed}, params: {opacity: 1.0, ramp: false}}

  # The models (tube and slab fits of the AAL labels) and their catalog.
  caudate: {type: shape.medial, fit: {labels: aal, label: 71, kind: tube}}
  putamen: {type: shape.medial, fit: {labels: aal, label: 73, kind: slab}}
  catalog: {type: catalog.scene, shapes: [caudate, putamen], reference: aal}

  # Textures: procedural (made once, disk-cached) and synthesized from exemplars.
  lobules:
    type: texture.procedural
    kind: blobs
    cells: 5
    colors: [[0.55, 0.25, 0.30, 1], [0.98, 0.78, 0.72, 1]]
  pen:
    type: texture.procedural
    kind: strokes
    cells: 10
    colors: [[0.15, 0.08, 0.05, 1], [0.93, 0.80, 0.62, 1]]
  grain: {type: texture.procedural, kind: noise, cells: 6, octaves: 3, size: 48}
  brick: {type: texture.synthesis, exemplar: ../data/textures/brick.png, size: 32, exemplar_size: 64, levels: 2}
  gravel: {type: texture.synthesis, exemplar: ../data/textures/gravel.png, size: 32, exemplar_size: 64, levels: 2}
  brick_to_gravel:
    type: texture.synthesis
    exemplar: ../data/textures/brick.png
    exemplar2: ../data/textures/gravel.png
    size: 32
    exemplar_size: 64
    levels: 2

  # Fig. 61: the thalami (AAL 77, 78) textured by lobules fixed in the world.
  thalami:
    type: shader.rules
    base: t1_gray.color
    labels: aal
    rules:
      - {label: 77, texture: lobules, transform: {scale: 0.06}}
      - {label: 78, texture: lobules, transform: {scale: 0.06}}
  world: {type: compositor.slice_view, volume: t1, orientation: axial, location: 8, field: 70, color: thalami.color}

  # Fig. 70: scale 0.03 (left) against 0.06 (right): half the scale, features twice the size.
  coarse:
    type: shader.rules
    base: t1_gray.color
    labels: aal
    rules:
      - {label: 77, texture: lobules, transform: {scale: 0.03}}
      - {label: 78, texture: lobules, transform: {scale: 0.03}}
  coarse_view: {type: compositor.slice_view, volume: t1, orientation: axial, location: 8, field: 70, color: coarse.color}
  scale: {type: compositor.tiles, views: [coarse_view, world], columns: 2}

  # Fig. 71: strokes along u on the caudate's boundary, in model space; lit. The boundary is
  # t = 1, where s is 0 or 1; the matrix reads the strokes' middle plane (s = 0.525, mid-row) instead,
  # as the seed's 2D stroke image: p = 3u, q = 2q (q the split q), the same on top and bottom.
  paper: {type: shader.fragment, file: ../shaders/fragments/surface_color.glsl, params: {rgba: [1, 1, 1, 1]}}
  caudate_pen:
    type: shader.fragment
    file: ../shaders/fragments/surface_model_texture.glsl
    inputs: {color: paper.color, solid: pen}
    params: {transform: {matrix: [[3, 0, 0, 0], [0, 2, 0, 0], [0, 0, 0, 0.525], [0, 0, 0, 1]]}}
  caudate_lit: {type: shader.fragment, file: ../shaders/fragments/surface_phong.glsl, inputs: {color: caudate_pen.textured}, params: {specular: 0.1}}
  caudate_skin: {type: shader.surface, mesh: caudate.surface, color: caudate_lit.shaded}
  strokes: {type: compositor.surface, surfaces: [caudate_skin]}

  # Fig. 76: the putamen's surface with a world-mapped grain, diffuse (left) and bumped by the
  # same grain (right).
  putamen_base: {type: shader.fragment, file: ../shaders/fragments/surface_color.glsl, params: {rgba: [0.80, 0.62, 0.40, 1]}}
  putamen_grain:
    type: shader.fragment
    file: ../shaders/fragments/surface_solid_texture.glsl
    inputs: {color: putamen_base.color, solid: grain}
    params: {transform: {scale: 0.08}, amount: 0.35}
  putamen_diffuse: {type: shader.fragment, file: ../shaders/fragments/surface_phong.glsl, inputs: {color: putamen_grain.textured}, params: {specular: 0.2}}
  putamen_relief:
    type: shader.fragment
    file: ../shaders/fragments/surface_bump.glsl
    inputs: {solid: grain}
    params: {transform: {scale: 0.08}, strength: 6, step: 0.4}
  putamen_bumped:
    type: shader.fragment
    file: ../shaders/fragments/surface_phong.glsl
    inputs: {color: putamen_grain.textured, normal: putamen_relief.bumped}
    params: {specular: 0.2}
  putamen_plain_skin: {type: shader.surface, mesh: putamen.surface, color: putamen_diffuse.shaded}
  putamen_bumped_skin: {type: shader.surface, mesh: putamen.surface, color: putamen_bumped.shaded}
  diffuse_view: {type: compositor.surface, surfaces: [putamen_plain_skin]}
  bumped_view: {type: compositor.surface, surfaces: [putamen_bumped_skin]}
  bump: {type: compositor.tiles, views: [diffuse_view, bumped_view], columns: 2}

  # Fig. 82: the synthesized textures, one period across each slice: brick, gravel, and brick
  # turning into gravel along p (left to right).
  white:
    type: shader.fragment
    source: |
      /*--- mgr-fragment
      name: white
      stage: classify
      outputs:
        color: {type: vec4}
      ---*/
      void mgr_white(out vec4 color) { color = vec4(1.0); }
  # The axial slice at z = 8 spans x and y 35 mm about (0, 17): one period across it.
  brick_slice: {type: shader.fragment, file: ../shaders/fragments/solid_texture.glsl, inputs: {color: white.color, solid: brick}, params: {transform: {scale: 0.0143, translate: [0.5, 0.257, 0]}}}
  gravel_slice: {type: shader.fragment, file: ../shaders/fragments/solid_texture.glsl, inputs: {color: white.color, solid: gravel}, params: {transform: {scale: 0.0143, translate: [0.5, 0.257, 0]}}}
  blend_slice: {type: shader.fragment, file: ../shaders/fragments/solid_texture.glsl, inputs: {color: white.color, solid: brick_to_gravel}, params: {transform: {scale: 0.0143, translate: [0.5, 0.257, 0]}}}
  brick_view: {type: compositor.slice_view, volume: t1, orientation: axial, location: 8, field: 70, color: brick_slice.textured}
  gravel_view: {type: compositor.slice_view, volume: t1, orientation: axial, location: 8, field: 70, color: gravel_slice.textured}
  blend_view: {type: compositor.slice_view, volume: t1, orientation: axial, location: 8, field: 70, color: blend_slice.textured}
  synthesis: {type: compositor.tiles, views: [brick_view, gravel_view, blend_view], columns: 3}

  # Fig. 84: gravel in the putamen's own coordinates, on an axial slice through it (left) and on
  # its surface (right).
  putamen_solid:
    type: shader.rules
    base: t1_gray.color
    x2u: catalog.x2u
    rules:
      - {object: 2, texture: gravel, mapping: model, transform: {scale: [2, 2, 1]}, amount: 0.85}
  solid_slice: {type: compositor.slice_view, volume: t1, orientation: axial, location: 2, field: 70, color: putamen_solid.color}
  putamen_model:
    type: shader.fragment
    file: ../shaders/fragments/surface_model_texture.glsl
    inputs: {color: putamen_base.color, solid: gravel}
    params: {transform: {scale: [2, 2, 1]}, amount: 0.85}
  putamen_model_lit: {type: shader.fragment, file: ../shaders/fragments/surface_phong.glsl, inputs: {color: putamen_model.textured}, params: {specular: 0.1}}
  putamen_model_skin: {type: shader.surface, mesh: putamen.surface, color: putamen_model_lit.shaded}
  solid_surface: {type: compositor.surface, surfaces: [putamen_model_skin]}
  solid: {type: compositor.tiles, views: [solid_slice, solid_surface], columns: 2}
output:
  size: [512, 256]
  view: bump
  camera: {azimuth: 60, elevation: 15, distance: 90, target: [20, -2, 6]}
