# expect: 8: low 3000 is above high 200
mgr: 1
nodes:
  ct: {type: image.volume, file: fixtures/small.nrrd}
  bone:
    type: image.segment
    source: ct
    threshold: [3000, 200]
