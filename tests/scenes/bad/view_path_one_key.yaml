# expect: 13: at least 2
mgr: 1
nodes:
  body: {type: image.phantom, kind: pelvis}
  tf: {type: transfer.function, points: [[-1000, 0, 0, 0, 0], [1000, 1, 1, 1, 0.5]]}
  body_value: {type: shader.fragment, file: ../../../shaders/fragments/sample.glsl, inputs: {volume: body.intensity}}
  classify: {type: shader.fragment, file: ../../../shaders/fragments/tf1d.glsl, inputs: {value: body_value.value, lut: tf}}
  view: {type: compositor.raycast, volume: body.intensity, color: classify.color}
output:
  paths:
    tour:
      keys:
        - {camera: {azimuth: 0}}
