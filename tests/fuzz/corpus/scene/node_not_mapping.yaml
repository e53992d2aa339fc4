# expect: 4: expected a mapping, got an integer 5
mgr: 1
nodes:
  ct: 5
