# expect: 6: rank
mgr: 1
nodes:
  p: {type: image.phantom, kind: ellipsoid, size: [24, 24, 24], ellipsoid: {radii: [6, 5, 4]}}
  ball: {type: shape.mesh, labels: p.labels,
    importance: {rank: 0}}
