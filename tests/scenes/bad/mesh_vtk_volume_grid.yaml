# expect: 5: is a VTK UNSTRUCTURED_GRID dataset; MGR reads POLYDATA
# stage: evaluate
mgr: 1
nodes:
  grid: {type: shape.mesh, file: fixtures/tetra_grid.vtk}
  skin: {type: shader.surface, mesh: grid, color: white.color}
  white: {type: shader.fragment, file: ../../../shaders/fragments/surface_color.glsl}
  view: {type: compositor.surface, surfaces: [skin]}
