# expect: 6: cannot find 'fixtures/no_such_ct.nrrd'
mgr: 1
nodes:
  ct:
    type: image.volume
    file: fixtures/no_such_ct.nrrd
