# expect: 11: the box's min must be below its max on every axis (y: 40 >= 20)
mgr: 1
nodes:
  ct: {type: image.volume, file: fixtures/small.nrrd}
  value: {type: shader.fragment, file: ../../../shaders/fragments/sample.glsl, inputs: {volume: ct}}
  gray: {type: shader.fragment, file: ../../../shaders/fragments/grayscale.glsl, inputs: {level: value.value}}
  view:
    type: compositor.raycast
    volume: ct
    color: gray.color
    crop: {min: [0, 40, 0], max: [100, 20, 100]}
