# expect: 7: unknown key 'windw' (did you mean 'window'?)
mgr: 1
nodes:
  ct:
    type: image.volume
    file: fixtures/small.nrrd
    windw: {center: 40, width: 400}
