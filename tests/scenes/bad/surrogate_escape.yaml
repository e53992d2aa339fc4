# expect: 4: malformed YAML: invalid unicode
mgr: 1
nodes:
  ct: {type: image.volume, file: "a\ud800b.nrrd"}
