# expect: 9: unknown key 'centre' (did you mean 'center'?)
mgr: 1
nodes:
  ct: {type: image.volume, file: fixtures/small.nrrd}
  value: {type: shader.fragment, file: ../../../shaders/fragments/sample.glsl, inputs: {volume: ct}}
  window:
    type: shader.fragment
    file: ../../../shaders/fragments/window.glsl
    params: {centre: 40}
    inputs: {value: value.value}
