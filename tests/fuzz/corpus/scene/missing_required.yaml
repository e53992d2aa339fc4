# expect: 4: missing required key 'file'
mgr: 1
nodes:
  ct:
    type: image.volume
    window: {center: 40, width: 400}
