# expect: 3: expected at least 1 entries, got 0
mgr: 1
nodes: {}
