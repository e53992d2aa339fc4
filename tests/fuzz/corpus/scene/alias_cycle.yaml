# expect: 3: an alias refers to a mapping or list that contains it
mgr: 1
nodes: &n
  a: *n
