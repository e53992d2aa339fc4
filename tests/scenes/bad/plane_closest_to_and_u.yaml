# A plane given both a u and a neighbour to be placed toward.
# expect: 9: give 'u' or 'closest_to', not both
mgr: 1
nodes:
  ell: {type: image.phantom, kind: ellipsoid, size: [80, 80, 60], spacing: [1, 1, 1], center: [0, 0, 0], ellipsoid: {center: [0, 0, 0], radii: [30, 20, 8]}}
  slab: {type: shape.medial, fit: {labels: ell.labels, kind: slab, grid: [10, 6]}}
  marker: {type: shape.mesh, file: ../../../scenes/meshes/marker.obj, transform: {translate: [15, 0, 25]}}
  cut:
    u: 0.4
    type: shape.plane
    model: slab.medial
    closest_to: marker
  s: {type: shader.fragment, file: ../../../shaders/fragments/sample.glsl, inputs: {volume: ell.intensity}}
  w: {type: shader.fragment, file: ../../../shaders/fragments/grayscale.glsl, inputs: {level: s.value}}
  v: {type: compositor.slice_view, volume: ell.intensity, plane: cut, color: w.color}
output: {view: v}
