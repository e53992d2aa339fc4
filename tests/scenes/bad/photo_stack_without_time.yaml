# expect: 21: a stack of key photos needs a time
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
  keys: {type: texture.stack, photos: [photo]}
  # A stack of key photos needs the key to show.
  skin:
    type: shader.photo
    base: base.color
    gradient: g.value
    labels: ct.labels
    label: 1
    photos:
      - {stack: keys, camera: front}
