# expect: 5: a cell refers to point 3; there are 3
# stage: evaluate
mgr: 1
nodes:
  broken: {type: shape.mesh, file: fixtures/bad_index.vtp}
  skin: {type: shader.surface, mesh: broken, color: white.color}
  white: {type: shader.fragment, file: ../../../shaders/fragments/surface_color.glsl}
  view: {type: compositor.surface, surfaces: [skin]}
