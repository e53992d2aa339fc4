mgr: 1
doc: >
  The empty-bladder pelvis pulled along a deformation field that elastix found by registering
  it to the filled one (tools/register-pelvis.sh writes the field and passes it with
  --set registered.file=...). At t = 0 the empty bladder; at t = 1 the pull I0(X + H(X))
  should look like the filled phantom (the same scene with pelvis.pelvis.bladder_fill=1 at
  t = 0). Sagittal and axial slices through the bladder in a soft-tissue window. The view
  `analytic` pulls along the phantom's own displacement instead (a radial growth of the
  bladder that also pushes its neighbours), for comparison.
nodes:
  pelvis:
    type: image.phantom
    kind: pelvis
    pelvis: {bladder_fill: 0.25, fill_to: 1.0}
    displacement: {convention: pull}
  registered: {type: image.field, file: deformationField.nrrd}
  pull: {type: shader.fragment, file: ../../shaders/fragments/warp_pull.glsl, inputs: {field: registered}}
  ct: {type: shader.fragment, file: ../../shaders/fragments/sample.glsl, inputs: {volume: pelvis.intensity}}
  window: {type: shader.fragment, file: ../../shaders/fragments/window.glsl, inputs: {value: ct.value}, params: {center: 40, width: 400}}
  grey: {type: shader.fragment, file: ../../shaders/fragments/grayscale.glsl, inputs: {level: window.windowed}, params: {opacity: 1.0, ramp: false}}
  sagittal: {type: compositor.slice_view, volume: pelvis.intensity, orientation: sagittal, location: 0, color: grey.color, position: pull.warped}
  axial: {type: compositor.slice_view, volume: pelvis.intensity, orientation: axial, location: 20, color: grey.color, position: pull.warped}
  both: {type: compositor.tiles, views: [sagittal, axial], columns: 2}

  own: {type: image.field, volume: pelvis.displacement}
  own_pull: {type: shader.fragment, file: ../../shaders/fragments/warp_pull.glsl, inputs: {field: own}}
  own_sagittal: {type: compositor.slice_view, volume: pelvis.intensity, orientation: sagittal, location: 0, color: grey.color, position: own_pull.warped}
  own_axial: {type: compositor.slice_view, volume: pelvis.intensity, orientation: axial, location: 20, color: grey.color, position: own_pull.warped}
  analytic: {type: compositor.tiles, views: [own_sagittal, own_axial], columns: 2}
output:
  size: [768, 384]
  view: both
