# stage: evaluate
# expect: 7: carries no (u, v, t)
mgr: 1
nodes:
  cube: {type: shape.mesh, file: ../../../nodes/shape/fixtures/cube.byu}
  # A mesh without -uvt and -mpos sidecars has no object coordinates to build a model from.
  model: {type: shape.medial, mesh: {surface: cube, kind: slab}}
