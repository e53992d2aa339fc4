# expect: 6: cycle: a -> b -> a
mgr: 1
nodes:
  a:
    type: image.segment
    source: b
    threshold: [1, 1]
  b:
    type: image.segment
    source: a
    threshold: [1, 1]
