# expect: 5: needs 'color' (a vec4 fragment output) or 'accumulated'
mgr: 1
nodes:
  ct: {type: image.volume, file: fixtures/small.nrrd}
  view: {type: compositor.raycast, volume: ct}
