# expect: 6: -5 must be greater than 0
mgr: 1
nodes:
  ct:
    type: image.volume
    window: {center: 40, width: -5}
    file: fixtures/small.nrrd
