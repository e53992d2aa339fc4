# expect: 12: 'sometimes' is not one of auto, off
mgr: 1
nodes:
  ct: {type: image.volume, file: fixtures/small.nrrd}
  value: {type: shader.fragment, file: ../../../shaders/fragments/sample.glsl, inputs: {volume: ct}}
  grey: {type: shader.fragment, file: ../../../shaders/fragments/grayscale.glsl, inputs: {level: value.value}}
  view:
    type: compositor.raycast
    volume: ct
    color: grey.color
    # Region-bounded fragments run only where rays cross their regions: auto or off.
    regions: sometimes
