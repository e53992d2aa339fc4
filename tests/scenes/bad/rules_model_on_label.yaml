# expect: 16: model mapping reads the object coordinates
mgr: 1
nodes:
  arc: {type: image.phantom, kind: tube, size: [24, 16, 24]}
  flat:
    type: shader.fragment
    source: "/*--- mgr-fragment\nname: flat\nstage: classify\noutputs:\n  color: {type: vec4}\n---*/\nvoid mgr_flat(out vec4 color) { color = vec4(1.0); }\n"
  stripes: {type: texture.procedural, size: 8}
  look:
    type: shader.rules
    base: flat.color
    labels: arc.labels
    rules:
      - label: 1
        texture: stripes
        mapping: model
  view: {type: compositor.raycast, volume: arc.intensity, color: look.color}
