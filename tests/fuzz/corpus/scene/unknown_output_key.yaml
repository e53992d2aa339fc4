# expect: 6: unknown key 'sise' (did you mean 'size'?)
mgr: 1
nodes:
  ct: {type: image.volume, file: fixtures/small.nrrd}
output:
  sise: [512, 512]
