# expect: 5: unknown node type 'image.volum' (did you mean 'image.volume'?)
mgr: 1
nodes:
  ct:
    type: image.volum
    file: fixtures/small.nrrd
