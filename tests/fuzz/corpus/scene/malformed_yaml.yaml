# expect: 5: malformed YAML
mgr: 1
nodes:
  ct: {type: image.volume, file: fixtures/small.nrrd
  other: {type: image.volume, file: fixtures/small.nrrd}
