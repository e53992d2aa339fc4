# expect: 2: missing required key 'mgr'
nodes:
  ct: {type: image.volume, file: fixtures/small.nrrd}
