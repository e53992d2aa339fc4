# expect: 6: node 'ct' (image.volume) has no output 'dose'; it has: volume
mgr: 1
nodes:
  ct: {type: image.volume, file: fixtures/small.nrrd}
  bone:
    source: ct.dose
    type: image.segment
    threshold: [200, 3000]
