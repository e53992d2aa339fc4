# expect: 5: has a vertex coordinate that is not a finite number
# stage: evaluate
mgr: 1
nodes:
  broken: {type: shape.mesh, file: fixtures/nan_vertex.stl}
  skin: {type: shader.surface, mesh: broken, color: white.color}
  white: {type: shader.fragment, file: ../../../shaders/fragments/surface_color.glsl}
  view: {type: compositor.surface, surfaces: [skin]}
