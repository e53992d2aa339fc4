# yaml-language-server: $schema=../schemas/editor.schema.json
mgr: 1
doc: >
  Photo mapping (docs/appearance.md, Photo mapping; the seed's Figs. 85, 87 and 91): the
  InVesalius CT head ray cast as scenes/ct_head.yaml, with a face photo mapped onto the skin
  label. The stand-in patient photo is scikit-image's astronaut (a face). Views: 'photo', one
  planar front camera; 'cylinder', the photo wrapped round the head's long axis (Eqn 7);
  'blend', the front camera and a second one at the patient's left, blended by n . v (its photo
  a grey texture, so that the weights show); 'keys', a key-photo stack halfway between two keys.
  Run tools/fetch-data.sh first.
nodes:
  ct:
    type: image.volume
    file: ../data/cranium/ct.nrrd
    window: {center: 40, width: 400}
  tissue:
    type: image.labels
    file: ../data/cranium/labels.nrrd
    table: ../data/cranium/labels.txt
  tf:
    type: transfer.function
    points:   # [HU, red, green, blue, opacity per mm]
      - [-1000, 0.0, 0.0, 0.0, 0.0]
      - [-300, 0.75, 0.50, 0.40, 0.0]
      - [-100, 0.85, 0.60, 0.50, 0.05]
      - [150, 0.90, 0.55, 0.45, 0.05]
      - [250, 0.95, 0.90, 0.80, 0.40]
      - [1500, 1.00, 1.00, 0.95, 0.95]
  ct_value: {type: shader.fragment, file: ../shaders/fragments/sample.glsl, inputs: {volume: ct}}
  ct_gradient_volume: {type: image.gradient, source: ct}
  ct_gradient: {type: shader.fragment, file: ../shaders/fragments/sample_vector.glsl, inputs: {volume: ct_gradient_volume}}
  classify: {type: shader.fragment, file: ../shaders/fragments/tf1d.glsl, inputs: {value: ct_value.value, lut: tf}}

  face: {type: image.2d, file: ../data/textures/astronaut.png}
  later: {type: image.2d, file: ../data/textures/gravel.png}
  keys: {type: texture.stack, photos: [face, later]}
  # The face photo's nose (pixel 224, 124) on the CT's nose (x 122, y 13, z 40 mm), 450 mm in
  # front of it; a focal length of 495 px matches the photo's eyes to the CT's orbits.
  front:
    type: camera.planar
    size: [512, 512]
    focal: [495, 495]
    centre: [224, 124]
    position: [122, -437, 40]
    look_at: [122, 13, 40]
  # 70 degrees round toward the patient's left (+x).
  side:
    type: camera.planar
    size: [512, 512]
    focal: [495, 495]
    position: [545, -141, 40]
    look_at: [122, 13, 40]
  # The face's middle column (p = 0.44) in front (phi), its eyes and chin 48 mm apart.
  wrap:
    type: camera.cylinder
    origin: [122, 110, -73]
    axis: [0, 0, 1]
    reference: [0, -1, 0]
    kappa: 0.0023
    phi: 0.44

  # The skin label is the region; opaque enough (0.5 per mm) that the photo reads as a surface.
  on_skin: {type: shader.photo, base: classify.color, gradient: ct_gradient.value, labels: tissue, label: 1, opacity: 0.5, photos: [{image: face, camera: front}]}
  wrapped: {type: shader.photo, base: classify.color, gradient: ct_gradient.value, labels: tissue, label: 1, opacity: 0.5, photos: [{image: face, camera: wrap}]}
  blended: {type: shader.photo, base: classify.color, gradient: ct_gradient.value, labels: tissue, label: 1, opacity: 0.5, photos: [{image: face, camera: front}, {image: later, camera: side}]}
  halfway: {type: shader.photo, base: classify.color, gradient: ct_gradient.value, labels: tissue, label: 1, opacity: 0.5, photos: [{stack: keys, time: 0.5, camera: front}]}

  shade_photo: {type: shader.fragment, file: ../shaders/fragments/phong.glsl, inputs: {color: on_skin.color, gradient: ct_gradient.value}, params: {ambient: 0.3, diffuse: 0.6, specular: 0.2, shininess: 20}}
  shade_wrapped: {type: shader.fragment, file: ../shaders/fragments/phong.glsl, inputs: {color: wrapped.color, gradient: ct_gradient.value}, params: {ambient: 0.3, diffuse: 0.6, specular: 0.2, shininess: 20}}
  shade_blended: {type: shader.fragment, file: ../shaders/fragments/phong.glsl, inputs: {color: blended.color, gradient: ct_gradient.value}, params: {ambient: 0.3, diffuse: 0.6, specular: 0.2, shininess: 20}}
  shade_halfway: {type: shader.fragment, file: ../shaders/fragments/phong.glsl, inputs: {color: halfway.color, gradient: ct_gradient.value}, params: {ambient: 0.3, diffuse: 0.6, specular: 0.2, shininess: 20}}

  photo: {type: compositor.raycast, volume: ct, color: shade_photo.shaded, step: 0.5}
  cylinder: {type: compositor.raycast, volume: ct, color: shade_wrapped.shaded, step: 0.5}
  blend: {type: compositor.raycast, volume: ct, color: shade_blended.shaded, step: 0.5}
  stack: {type: compositor.raycast, volume: ct, color: shade_halfway.shaded, step: 0.5}
output:
  size: [512, 512]
  view: photo
  camera: {azimuth: 25, elevation: 5, distance: 420}
