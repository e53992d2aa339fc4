# expect: 12: texture3d
mgr: 1
nodes:
  ct: {type: image.phantom, kind: ellipsoid}
  g: {type: shader.fragment, file: ../../../shaders/fragments/gradient.glsl, inputs: {volume: ct.intensity}}
  # The height field must be a solid texture, not a volume.
  relief:
    type: shader.fragment
    file: ../../../shaders/fragments/bump.glsl
    inputs:
      gradient: g.gradient
      solid: ct.intensity
