# expect: 7: duplicate key 'file' (first at line 6)
mgr: 1
nodes:
  ct:
    type: image.volume
    file: fixtures/small.nrrd
    file: fixtures/other.nrrd
