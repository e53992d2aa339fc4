# expect: 14: at most 4 important shapes
# stage: evaluate
mgr: 1
nodes:
  p: {type: image.phantom, kind: ellipsoid, size: [24, 24, 24], ellipsoid: {radii: [6, 5, 4]}}
  value: {type: shader.fragment, file: ../../../shaders/fragments/sample.glsl, inputs: {volume: p.intensity}}
  gray: {type: shader.fragment, file: ../../../shaders/fragments/grayscale.glsl, inputs: {level: value.value}}
  a: {type: shape.mesh, labels: p.labels, importance: {rank: 1}}
  b: {type: shape.mesh, labels: p.labels, importance: {rank: 2}}
  c: {type: shape.mesh, labels: p.labels, importance: {rank: 3}}
  d: {type: shape.mesh, labels: p.labels, importance: {rank: 4}}
  e: {type: shape.mesh, labels: p.labels, importance: {rank: 5}}
  view: {type: compositor.raycast, volume: p.intensity, color: gray.color,
    important: [a, b, c, d, e]}
