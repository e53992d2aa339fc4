# expect: 4: cycle: a -> b -> c -> a
mgr: 1
nodes:
  a: {type: image.segment, source: c, threshold: [1, 1]}
  b: {type: image.segment, source: a, threshold: [1, 1]}
  c: {type: image.segment, source: b, threshold: [1, 1]}
