# expect: 10: 'outside' maps 'color' to an input of its type
mgr: 1
nodes:
  ct: {type: image.volume, file: fixtures/small.nrrd}
  value: {type: shader.fragment, file: ../../../shaders/fragments/sample.glsl, inputs: {volume: ct}}
  grey: {type: shader.fragment, file: ../../../shaders/fragments/grayscale.glsl, inputs: {level: value.value}}
  tint:
    type: shader.fragment
    inputs: {base: grey.color}
    source: |
      /*--- mgr-fragment
      name: tint
      stage: classify
      inputs: {base: {type: vec4}, position: {type: vec3, builtin: position}}
      outputs: {color: {type: vec4}}
      outside: {color: basis}
      ---*/
      void mgr_tint(vec4 base, vec3 position, out vec4 color) { color = base * 0.5; }
  view: {type: compositor.raycast, volume: ct, color: tint.color}
