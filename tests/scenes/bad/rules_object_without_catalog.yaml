# expect: 12: needs the node's x2u
mgr: 1
nodes:
  arc: {type: image.phantom, kind: tube, size: [24, 16, 24]}
  flat:
    type: shader.fragment
    source: "/*--- mgr-fragment\nname: flat\nstage: classify\noutputs:\n  color: {type: vec4}\n---*/\nvoid mgr_flat(out vec4 color) { color = vec4(1.0); }\n"
  look:
    type: shader.rules
    base: flat.color
    rules:
      - {object: 1, color: [1, 0, 0, 1]}
  view: {type: compositor.raycast, volume: arc.intensity, color: look.color}
