# expect: 7: expects a vec4, but 'value.value' is a float
mgr: 1
nodes:
  ct: {type: image.volume, file: fixtures/small.nrrd}
  value: {type: shader.fragment, file: ../../../shaders/fragments/sample.glsl, inputs: {volume: ct}}
  view:
    color: value.value
    type: compositor.raycast
    volume: ct
