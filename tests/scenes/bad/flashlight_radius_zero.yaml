# expect: 4: radius
mgr: 1
nodes:
  torch: {type: shape.flashlight, center: [0, 0, 0], radius: 0}
