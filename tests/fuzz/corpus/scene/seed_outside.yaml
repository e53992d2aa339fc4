# stage: evaluate
# expect: 10: seed (500, 0, 0) mm is outside the source volume
mgr: 1
nodes:
  ct: {type: image.volume, file: fixtures/small.nrrd}
  bone:
    type: image.segment
    source: ct
    threshold: [0, 300]
    component: {seed: [500, 0, 0]}
