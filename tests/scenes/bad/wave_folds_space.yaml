# expect: 8: folds space over
mgr: 1
nodes:
  p: {type: image.phantom, kind: ellipsoid}
  # 2 pi x 12 / 40 is about 1.9: x -> x + d(x) would fold over.
  wave:
    type: image.field
    wave: {over: p.intensity, amplitude: 12, wavelength: 40}
