# expect: 5: no triangles
# stage: evaluate
mgr: 1
nodes:
  points: {type: shape.mesh, file: fixtures/no_faces.obj}
  skin: {type: shader.surface, mesh: points, color: white.color}
  white: {type: shader.fragment, file: ../../../shaders/fragments/surface_color.glsl}
  view: {type: compositor.surface, surfaces: [skin]}
