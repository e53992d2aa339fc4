# expect: 5: duplicate key 'ct' (first at line 4)
mgr: 1
nodes:
  ct: {type: image.volume, file: fixtures/small.nrrd}
  ct: {type: image.volume, file: fixtures/small.nrrd}
