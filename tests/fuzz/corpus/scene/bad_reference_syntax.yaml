# expect: 6: 'ct!' does not match the pattern
mgr: 1
nodes:
  ct: {type: image.volume, file: fixtures/small.nrrd}
  bone:
    source: ct!
    type: image.segment
    threshold: [200, 3000]
