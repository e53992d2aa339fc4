# expect: 7: builtin 'normal' is not offered by raycast.glsl
mgr: 1
nodes:
  ct: {type: image.volume, file: fixtures/small.nrrd}
  value: {type: shader.fragment, file: ../../../shaders/fragments/sample.glsl, inputs: {volume: ct}}
  gray: {type: shader.fragment, file: ../../../shaders/fragments/grayscale.glsl, inputs: {level: value.value}}
  lit: {type: shader.fragment, file: ../../../shaders/fragments/surface_phong.glsl, inputs: {color: gray.color}}
  view: {type: compositor.raycast, volume: ct, color: lit.shaded}
