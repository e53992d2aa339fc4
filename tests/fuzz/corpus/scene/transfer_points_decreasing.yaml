# expect: 8: values must increase
mgr: 1
nodes:
  tf:
    type: transfer.function
    points:
      - [100, 0, 0, 0, 0]
      - [50, 1, 1, 1, 1]
