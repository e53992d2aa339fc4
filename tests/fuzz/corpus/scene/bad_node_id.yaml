# expect: 4: node id 'Head-CT': use lowercase letters, digits and '_'
mgr: 1
nodes:
  Head-CT: {type: image.volume, file: fixtures/small.nrrd}
