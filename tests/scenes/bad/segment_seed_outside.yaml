# expect: 10: is not inside the thresholded region
# stage: evaluate
mgr: 1
nodes:
  body: {type: image.phantom, kind: pelvis}
  sinus:
    type: image.segment
    source: body.intensity
    threshold: [-1024, -400]
    component: {seed: [0, 0, 0]}
