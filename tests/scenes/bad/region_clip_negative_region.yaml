# A label value below 0 in region_clip's regions.
# expect: 15: -2 is below the minimum 0.0
mgr: 1
nodes:
  pelvis: {type: image.phantom, kind: pelvis}
  organs: {type: transfer.label_colors, labels: pelvis.labels, colors: {"3": [1, 1, 0, 1]}}
  classify: {type: shader.fragment, file: ../../../shaders/fragments/label_color.glsl, inputs: {labels: pelvis.labels, colors: organs}}
  cut: {type: shape.plane, orientation: coronal, position: -40}
  open:
    type: shader.fragment
    file: ../../../shaders/fragments/region_clip.glsl
    inputs: {color: classify.color, labels: pelvis.labels, plane: cut}
    params:
      cap: 1
      regions: [3, -2, 0, 0]
  view: {type: compositor.raycast, volume: pelvis.intensity, color: open.clipped}
output: {view: view}
