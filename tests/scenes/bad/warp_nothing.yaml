# expect: 7: give a 'volume' or 'labels'
mgr: 1
nodes:
  p: {type: image.phantom, kind: ellipsoid}
  wave: {type: image.field, wave: {over: p.intensity}}
  # Nothing to warp.
  nothing: {type: image.warp, field: wave}
