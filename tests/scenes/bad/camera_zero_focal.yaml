# expect: 8: focal lengths must be positive
mgr: 1
nodes:
  # A focal length of zero makes the camera singular.
  front:
    type: camera.planar
    size: [640, 480]
    focal: [0, 800]
    position: [0, -500, 0]
    look_at: [0, 0, 0]
