# A morph between images on different grids (the CT's 3 mm grid and the dose's 4 mm one).
# expect: 11: 'pelvis.dose' is not on the grid of 'pelvis.intensity'
# stage: evaluate
mgr: 1
nodes:
  pelvis: {type: image.phantom, kind: pelvis, displacement: {convention: pull}}
  h: {type: image.field, volume: pelvis.displacement}
  m:
    type: shader.fragment
    file: ../../../shaders/fragments/morph.glsl
    inputs: {from: pelvis.intensity, to: pelvis.dose, field: h}
  w: {type: shader.fragment, file: ../../../shaders/fragments/window.glsl, inputs: {value: m.value}}
  g: {type: shader.fragment, file: ../../../shaders/fragments/grayscale.glsl, inputs: {level: w.windowed}}
  view: {type: compositor.slice_view, volume: pelvis.intensity, orientation: axial, color: g.color}
