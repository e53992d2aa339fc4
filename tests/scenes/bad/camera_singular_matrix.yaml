# expect: 8: the left 3 x 3 of the projection matrix is singular
mgr: 1
nodes:
  # The first two rows of M are parallel: no camera projects like this.
  calibrated:
    type: camera.planar
    size: [640, 480]
    matrix: [[1, 2, 3, 4], [2, 4, 6, 1], [0, 1, 0, 500]]
