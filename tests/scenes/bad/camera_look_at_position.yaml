# expect: 10: look_at - position must be a finite, non-zero direction
mgr: 1
nodes:
  # The camera looks at its own centre: no view direction.
  front:
    type: camera.planar
    size: [640, 480]
    focal: [800, 800]
    position: [10, -500, 0]
    look_at: [10, -500, 0]
