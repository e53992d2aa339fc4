# Two segments merged into one label map, both left at the default label value 1: the merged
# map could not tell them apart.
# expect: 10: label value 1 is in both 'bone' and 'bladder': give the segments different 'label' values
# stage: evaluate
mgr: 1
nodes:
  pelvis: {type: image.phantom, kind: pelvis}
  bone: {type: image.segment, source: pelvis.labels, threshold: [2, 2], component: all}
  bladder: {type: image.segment, source: pelvis.labels, threshold: [3, 3], component: all}
  regions: {type: image.merge, labels: [bone, bladder]}
  organs: {type: transfer.label_colors, labels: regions, colors: {"1": [1, 1, 0, 1]}}
  classify: {type: shader.fragment, file: ../../../shaders/fragments/label_color.glsl, inputs: {labels: regions, colors: organs}}
  view: {type: compositor.raycast, volume: pelvis.intensity, color: classify.color}
output: {view: view}
