# expect: 6: is a fetch fragment (sample.glsl); surface.glsl runs attributes, shade, composite
mgr: 1
nodes:
  ct: {type: image.volume, file: fixtures/small.nrrd}
  blob: {type: shape.mesh, file: ../../../nodes/shape/fixtures/cube.byu}
  value: {type: shader.fragment, file: ../../../shaders/fragments/sample.glsl, inputs: {volume: ct}}
  gray: {type: shader.fragment, file: ../../../shaders/fragments/grayscale.glsl, inputs: {level: value.value}}
  skin: {type: shader.surface, mesh: blob, color: gray.color}
  view: {type: compositor.surface, surfaces: [skin]}
