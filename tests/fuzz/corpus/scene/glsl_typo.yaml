# expect: 6: typo.glsl:12: error: `valeu' undeclared
mgr: 1
nodes:
  ct: {type: image.volume, file: fixtures/small.nrrd}
  value: {type: shader.fragment, file: ../../../shaders/fragments/sample.glsl, inputs: {volume: ct}}
  look:
    type: shader.fragment
    file: ../../../nodes/shader/fixtures/typo.glsl
    inputs: {value: value.value}
  view: {type: compositor.raycast, volume: ct, color: look.color}
