# expect: 8: 'layer' picks a layer of a 3D Slicer segmentation
# 'layer' is for .seg.nrrd files; the Cranium labels are a plain label map.
mgr: 1
nodes:
  labels:
    type: image.labels
    file: ../../../data/cranium/labels.nrrd
    layer: 1
