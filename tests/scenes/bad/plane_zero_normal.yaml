# expect: 6: a plane's normal must not be zero
mgr: 1
nodes:
  ct: {type: image.volume, file: fixtures/small.nrrd}
  value: {type: shader.fragment, file: ../../../shaders/fragments/sample.glsl, inputs: {volume: ct}}
  cut: {type: shape.plane, point: [0, 0, 0], normal: [0, 0, 0]}
  gray: {type: shader.fragment, file: ../../../shaders/fragments/grayscale.glsl, inputs: {level: value.value}}
  view: {type: compositor.raycast, volume: ct, color: gray.color, clip: [cut]}
