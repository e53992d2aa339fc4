# expect: 7: the photo size must be at least 1 x 1 pixels
mgr: 1
nodes:
  # A photo of no pixels.
  front:
    type: camera.planar
    size: [640, 0]
    focal: [800, 800]
    position: [0, -500, 0]
    look_at: [0, 0, 0]
