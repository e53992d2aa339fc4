# expect: 2: expected 1, got 2
mgr: 2
nodes:
  ct: {type: image.volume, file: fixtures/small.nrrd}
