# stage: evaluate
# expect: 8: is a tube, this fit a slab
mgr: 1
nodes:
  arc: {type: image.phantom, kind: tube}
  rod: {type: shape.medial, fit: {labels: arc.labels, kind: tube, grid: [10, 1], spokes: 12}}
  # A fit follows a model of its own kind only.
  sheet: {type: shape.medial, fit: {labels: arc.labels, kind: slab, like: rod}}
