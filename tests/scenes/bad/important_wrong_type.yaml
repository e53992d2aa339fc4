# expect: 8: important
mgr: 1
nodes:
  p: {type: image.phantom, kind: ellipsoid, size: [24, 24, 24], ellipsoid: {radii: [6, 5, 4]}}
  value: {type: shader.fragment, file: ../../../shaders/fragments/sample.glsl, inputs: {volume: p.intensity}}
  gray: {type: shader.fragment, file: ../../../shaders/fragments/grayscale.glsl, inputs: {level: value.value}}
  view: {type: compositor.raycast, volume: p.intensity, color: gray.color,
    important: [p.intensity]}
