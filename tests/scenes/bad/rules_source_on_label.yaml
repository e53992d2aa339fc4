# expect: 19: give the rule an object, not a label
mgr: 1
nodes:
  arc: {type: image.phantom, kind: tube, size: [24, 16, 24]}
  flat:
    type: shader.fragment
    source: "/*--- mgr-fragment\nname: flat\nstage: classify\noutputs:\n  color: {type: vec4}\n---*/\nvoid mgr_flat(out vec4 color) { color = vec4(1.0); }\n"
  tube: {type: shape.medial, fit: {labels: arc.labels, kind: tube, grid: [8, 1], spokes: 8}}
  cat: {type: catalog.scene, shapes: [tube], reference: arc.labels}
  look:
    type: shader.rules
    base: flat.color
    x2u: cat.x2u
    labels: arc.labels
    rules:
      # A source is read through the object's own (u, v, t); a label has none.
      - label: 1
        source:
          catalog: cat
          volume: arc.intensity
          window: {center: 0, width: 1000}
  view: {type: compositor.raycast, volume: arc.intensity, color: look.color}
