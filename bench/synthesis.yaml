mgr: 1
doc: >
  The synthesis timing (docs/appearance.md): texture.synthesis at its defaults (64^3 from a
  128^2 exemplar) from scikit-image's brick, grass and gravel, and brick turning into gravel.
  The node is disk-cached, so time it uncached, one view (one texture) at a time:
  mgr bench bench/synthesis.yaml --no-cache --frames 1 --view brick (then grass, gravel, blend);
  build_ms is the synthesis.
nodes:
  t1: {type: image.volume, file: ../data/mricron/ch2better.nii.gz}
  brick_texture: {type: texture.synthesis, exemplar: ../data/textures/brick.png}
  grass_texture: {type: texture.synthesis, exemplar: ../data/textures/grass.png}
  gravel_texture: {type: texture.synthesis, exemplar: ../data/textures/gravel.png}
  blend_texture: {type: texture.synthesis, exemplar: ../data/textures/brick.png, exemplar2: ../data/textures/gravel.png}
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
  brick_slice: {type: shader.fragment, file: ../shaders/fragments/solid_texture.glsl, inputs: {color: white.color, solid: brick_texture}}
  grass_slice: {type: shader.fragment, file: ../shaders/fragments/solid_texture.glsl, inputs: {color: white.color, solid: grass_texture}}
  gravel_slice: {type: shader.fragment, file: ../shaders/fragments/solid_texture.glsl, inputs: {color: white.color, solid: gravel_texture}}
  blend_slice: {type: shader.fragment, file: ../shaders/fragments/solid_texture.glsl, inputs: {color: white.color, solid: blend_texture}}
  brick: {type: compositor.slice_view, volume: t1, color: brick_slice.textured}
  grass: {type: compositor.slice_view, volume: t1, color: grass_slice.textured}
  gravel: {type: compositor.slice_view, volume: t1, color: gravel_slice.textured}
  blend: {type: compositor.slice_view, volume: t1, color: blend_slice.textured}
output:
  size: [256, 256]
  view: brick
