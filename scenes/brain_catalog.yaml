# yaml-language-server: $schema=../schemas/editor.schema.json
mgr: 1
doc: >
  Model-guided coordinates on real anatomy: the left caudate fitted as a tube and the left
  putamen as a slab, from the AAL atlas (mricron-data), put into one scene catalog and ray cast
  with their object coordinates as colour (red = u along, green = v around, blue = t through),
  as in the seed's Figs. 62 and 67. The view `window` cuts a window into the putamen by its own
  coordinates (u 0.25-0.75, v 0.05-0.45: its top sheet, t 0.4-1: the outer part of the wall) and
  lights the window's floor and walls as caps (mgr render scenes/brain_catalog.yaml --view
  window). Run tools/fetch-data.sh first.
nodes:
  aal:
    type: image.labels
    file: ../data/mricron/aal.nii.gz
    table: ../data/mricron/aal.nii.txt
  caudate:
    type: shape.medial
    fit: {labels: aal, label: 71, kind: tube}
  putamen:
    type: shape.medial
    fit: {labels: aal, label: 73, kind: slab}
  catalog:
    type: catalog.scene
    shapes: [caudate, putamen]
    reference: aal
  uvt:
    type: shader.fragment
    file: ../shaders/fragments/catalog_uvt.glsl
    inputs: {x2u: catalog.x2u}
    params: {opacity: 0.6}
  view:
    type: compositor.raycast
    volume: aal
    color: uvt.color
    step: 0.5

  # The window: the objects solid in their (u, v, t) colours, lit by the T1's gradient, with
  # the window's faces lit flat as caps.
  t1: {type: image.volume, file: ../data/mricron/ch2better.nii.gz}
  t1_gradient_volume: {type: image.gradient, source: t1}
  t1_gradient: {type: shader.fragment, file: ../shaders/fragments/sample_vector.glsl, inputs: {volume: t1_gradient_volume}}
  solid:
    type: shader.fragment
    file: ../shaders/fragments/catalog_uvt.glsl
    inputs: {x2u: catalog.x2u}
    params: {opacity: 1.0}
  cut:
    type: shader.fragment
    file: ../shaders/fragments/catalog_window.glsl
    inputs: {color: solid.color, x2u: catalog.x2u}
    params: {object: 2, u: [0.25, 0.75], v: [0.05, 0.45], t: [0.4, 1.0], cap: 1.5}
  lit:
    type: shader.fragment
    file: ../shaders/fragments/phong.glsl
    inputs: {color: cut.windowed, gradient: t1_gradient.value, cut_normal: cut.cap_normal}
    params: {min_gradient: 15}
  window:
    type: compositor.raycast
    volume: aal
    color: lit.shaded
    step: 0.5
output:
  size: [512, 512]
  view: view
  camera: {azimuth: 60, elevation: 25, distance: 170, target: [20, -4, 6]}
