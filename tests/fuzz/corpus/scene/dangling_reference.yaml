# expect: 7: no node named 'ctt' (did you mean 'ct'?)
mgr: 1
nodes:
  ct: {type: image.volume, file: fixtures/small.nrrd}
  bone:
    type: image.segment
    source: ctt
    threshold: [200, 3000]
