# stage: evaluate
# expect: 19: key photo 1 ('big') is 128 x 128 pixels
mgr: 1
nodes:
  ct: {type: image.phantom, kind: ellipsoid}
  g_volume: {type: image.gradient, source: ct.intensity}
  g: {type: shader.fragment, file: ../../../shaders/fragments/sample_vector.glsl, inputs: {volume: g_volume}}
  v: {type: shader.fragment, file: ../../../shaders/fragments/sample.glsl, inputs: {volume: ct.intensity}}
  c: {type: shader.fragment, file: ../../../shaders/fragments/window.glsl, inputs: {value: v.value}}
  base: {type: shader.fragment, file: ../../../shaders/fragments/grayscale.glsl, inputs: {level: c.windowed}}
  photo: {type: image.2d, file: fixtures/tiny_4x4.png}
  front: {type: camera.planar, size: [4, 4], focal: [4, 4], position: [0, -500, 0], look_at: [0, 0, 0]}
  big: {type: image.2d, file: ../../golden/phantom_pelvis.png}
  # Key photos must be aligned, of one size: 4 x 4 and 128 x 128 are not.
  keys:
    type: texture.stack
    photos:
      - photo
      - big
