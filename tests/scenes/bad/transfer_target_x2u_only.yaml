# stage: evaluate
# expect: 15: give x2u the target catalog itself
mgr: 1
nodes:
  ell: {type: image.phantom, kind: ellipsoid, size: [48, 40, 32], spacing: [1.5, 1.5, 1.5], ellipsoid: {radii: [24, 16, 8], value: 1000}}
  slab: {type: shape.medial, fit: {labels: ell.labels, kind: slab, grid: [8, 5]}}
  cat: {type: catalog.scene, shapes: [slab], reference: ell.labels}
  v: {type: shader.fragment, file: ../../../shaders/fragments/sample.glsl, inputs: {volume: ell.intensity}}
  c: {type: shader.fragment, file: ../../../shaders/fragments/window.glsl, inputs: {value: v.value}}
  base: {type: shader.fragment, file: ../../../shaders/fragments/grayscale.glsl, inputs: {level: c.windowed}}
  # A source rule needs the target's kinds, which only the catalog itself carries.
  look:
    type: shader.rules
    base: base.color
    x2u: cat.x2u
    rules:
      - object: 1
        source: {catalog: cat, volume: ell.intensity}
  view: {type: compositor.slice_view, volume: ell.intensity, color: look.color}
