# A volume wired where a warp fragment expects a displacement field.
# expect: 6: expects field, but 'pelvis.displacement' (image.phantom) outputs volume
mgr: 1
nodes:
  pelvis: {type: image.phantom, kind: pelvis}
  pull: {type: shader.fragment, file: ../../../shaders/fragments/warp_pull.glsl, inputs: {field: pelvis.displacement}}
