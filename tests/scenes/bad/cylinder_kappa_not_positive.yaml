# expect: 8: the stretch kappa must be positive
mgr: 1
nodes:
  # kappa = 0 maps the whole height to one row.
  wrap:
    type: camera.cylinder
    origin: [0, 0, 0]
    kappa: 0
