# stage: evaluate
# expect: 21: is a slab and the source's object 1
mgr: 1
nodes:
  ell: {type: image.phantom, kind: ellipsoid, size: [48, 40, 32], spacing: [1.5, 1.5, 1.5], ellipsoid: {radii: [24, 16, 8], value: 1000}}
  slab: {type: shape.medial, fit: {labels: ell.labels, kind: slab, grid: [8, 5]}}
  target: {type: catalog.scene, shapes: [slab], reference: ell.labels}
  arc: {type: image.phantom, kind: tube}
  rod: {type: shape.medial, fit: {labels: arc.labels, kind: tube, grid: [10, 1], spokes: 12}}
  source: {type: catalog.scene, shapes: [rod], reference: arc.labels}
  v: {type: shader.fragment, file: ../../../shaders/fragments/sample.glsl, inputs: {volume: ell.intensity}}
  c: {type: shader.fragment, file: ../../../shaders/fragments/window.glsl, inputs: {value: v.value}}
  base: {type: shader.fragment, file: ../../../shaders/fragments/grayscale.glsl, inputs: {level: c.windowed}}
  # The slab's (u, v, t) read through a tube's: no correspondence between the two topologies.
  look:
    type: shader.rules
    base: base.color
    x2u: target
    rules:
      - object: 1
        source: {catalog: source, volume: arc.intensity}
  view: {type: compositor.slice_view, volume: ell.intensity, color: look.color}
