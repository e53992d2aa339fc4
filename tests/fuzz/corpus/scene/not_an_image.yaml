# expect: 4: not a readable NRRD file (corrupt, truncated, or another format)
mgr: 1
nodes:
  ct: {type: image.volume, file: fixtures/notes.nrrd}
