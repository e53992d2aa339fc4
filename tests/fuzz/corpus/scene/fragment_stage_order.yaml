# expect: 7: comes from 'window' (classify stage), which runs after this fetch fragment
mgr: 1
nodes:
  ct: {type: image.volume, file: fixtures/small.nrrd}
  value: {type: shader.fragment, file: ../../../shaders/fragments/sample.glsl, inputs: {volume: ct}}
  window: {type: shader.fragment, file: ../../../shaders/fragments/window.glsl, inputs: {value: value.value}}
  early:
    type: shader.fragment
    inputs: {value: window.windowed}
    source: |
      /*--- mgr-fragment
      name: early
      stage: fetch
      inputs: {value: {type: float}}
      outputs: {color: {type: vec4}}
      ---*/
      void mgr_early(float value, out vec4 color) { color = vec4(value); }
  view: {type: compositor.raycast, volume: ct, color: early.color}
