# expect: 7: unknown key 'widht' (did you mean 'width'?)
mgr: 1
nodes:
  ct:
    type: image.volume
    file: fixtures/small.nrrd
    window: {center: 40, widht: 400}
