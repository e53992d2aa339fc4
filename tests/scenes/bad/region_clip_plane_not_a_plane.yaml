# A vignette author wires the labels where region_clip wants the plane.
# expect: 13: expects plane, but 'pelvis.labels' (image.phantom) outputs labels
mgr: 1
nodes:
  pelvis: {type: image.phantom, kind: pelvis}
  organs: {type: transfer.label_colors, labels: pelvis.labels, colors: {"3": [1, 1, 0, 1]}}
  classify: {type: shader.fragment, file: ../../../shaders/fragments/label_color.glsl, inputs: {labels: pelvis.labels, colors: organs}}
  cut: {type: shape.plane, orientation: coronal, position: -40}
  open:
    type: shader.fragment
    file: ../../../shaders/fragments/region_clip.glsl
    inputs:
      plane: pelvis.labels
      color: classify.color
      labels: pelvis.labels
    params: {regions: [3, 0, 0, 0]}
  view: {type: compositor.raycast, volume: pelvis.intensity, color: open.clipped}
output: {view: view}
