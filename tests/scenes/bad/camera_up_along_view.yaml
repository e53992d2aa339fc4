# expect: 11: up is parallel to the view direction
mgr: 1
nodes:
  # Looking straight down the up direction leaves the photo's roll undefined.
  top:
    type: camera.planar
    size: [640, 480]
    focal: [800, 800]
    position: [0, 0, 500]
    look_at: [0, 0, 0]
    up: [0, 0, 1]
