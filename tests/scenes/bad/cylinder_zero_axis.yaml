# expect: 8: the axis must be a finite, non-zero direction
mgr: 1
nodes:
  # An axis of zero length has no direction to wrap the photo round.
  wrap:
    type: camera.cylinder
    origin: [0, 0, 0]
    axis: [0, 0, 0]
