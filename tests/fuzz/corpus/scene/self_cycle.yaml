# expect: 6: cycle: a -> a
mgr: 1
nodes:
  a:
    type: image.segment
    source: a
    threshold: [1, 1]
