# expect: 10: the light lies inside
# stage: evaluate
mgr: 1
nodes:
  p: {type: image.phantom, kind: ellipsoid, size: [24, 24, 24], ellipsoid: {radii: [6, 5, 4]}}
  value: {type: shader.fragment, file: ../../../shaders/fragments/sample.glsl, inputs: {volume: p.intensity}}
  gray: {type: shader.fragment, file: ../../../shaders/fragments/grayscale.glsl, inputs: {level: value.value}}
  ball: {type: shape.mesh, labels: p.labels, importance: {rank: 1}}
  view: {type: compositor.raycast, volume: p.intensity, color: gray.color, important: [ball],
    shadow: {light: [0, 0, 0]}}
