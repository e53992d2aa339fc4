# expect: 4: more than the memory budget
mgr: 1
nodes:
  ct: {type: image.volume, file: fixtures/absurd.nrrd}
