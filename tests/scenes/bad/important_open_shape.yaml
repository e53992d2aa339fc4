# expect: 5: an important shape must be closed
# stage: evaluate
mgr: 1
nodes:
  leaf: {type: shape.mesh, file: fixtures/open_triangle.obj, importance: {rank: 1}}
