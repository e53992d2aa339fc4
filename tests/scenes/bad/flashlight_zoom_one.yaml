# expect: 5: zoom
mgr: 1
nodes:
  torch: {type: shape.flashlight, center: [0, 0, 0], radius: 5,
    zoom: 1}
