mgr: 1
doc: >
  Model-guided coordinates on real anatomy: the left caudate fitted as a tube and the left
  putamen as a slab, from the AAL atlas (mricron-data), put into one scene catalog and ray cast
  with their object coordinates as colour (red = u along, green = v around, blue = t through),
  as in the seed's Figs. 62 and 67. Run tools/fetch-data.sh first.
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
output:
  size: [512, 512]
  view: view
  camera: {azimuth: 60, elevation: 25, distance: 170, target: [20, -4, 6]}
