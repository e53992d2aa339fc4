# expect: 4: an alias refers to a mapping or list that contains it
mgr: 1
nodes:
  ct: &a {type: image.volume, file: *a}
