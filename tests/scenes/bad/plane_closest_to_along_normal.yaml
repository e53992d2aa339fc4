# A working slice placed toward a neighbour that lies straight above a slab, in the mode whose
# plane faces it: the plane would have to turn 82 degrees to hold both closest points.
# expect: 13: the plane would turn 82 degrees to hold both closest points; use the other mode
# stage: evaluate
mgr: 1
nodes:
  ell: {type: image.phantom, kind: ellipsoid, size: [80, 80, 60], spacing: [1, 1, 1], center: [0, 0, 0], ellipsoid: {center: [0, 0, 0], radii: [30, 20, 8]}}
  slab: {type: shape.medial, fit: {labels: ell.labels, kind: slab, grid: [10, 6]}}
  marker: {type: shape.mesh, file: ../../../scenes/meshes/marker.obj, transform: {translate: [15, 0, 25]}}
  cut:
    type: shape.plane
    model: slab.medial
    closest_to: marker
    mode: along
  s: {type: shader.fragment, file: ../../../shaders/fragments/sample.glsl, inputs: {volume: ell.intensity}}
  w: {type: shader.fragment, file: ../../../shaders/fragments/grayscale.glsl, inputs: {level: s.value}}
  v: {type: compositor.slice_view, volume: ell.intensity, plane: cut, color: w.color}
output: {view: v}
