# expect: 7: has no (u, v, t), which fragment 'coords' (surface_uvt.glsl) reads
# stage: evaluate
mgr: 1
nodes:
  phantom: {type: image.phantom, kind: ellipsoid, size: [24, 24, 24], spacing: [1, 1, 1], ellipsoid: {radii: [8, 6, 5]}}
  blob: {type: shape.mesh, labels: phantom.labels}
  skin: {type: shader.surface, mesh: blob, color: coords.color}
  coords: {type: shader.fragment, file: ../../../shaders/fragments/surface_uvt.glsl}
  view: {type: compositor.surface, surfaces: [skin]}
