# yaml-language-server: $schema=../schemas/editor.schema.json
mgr: 1
doc: >
  Vignette V3, patient setup validation (the seed's §5.2.4, Fig. 137; docs/gallery.md), on the
  analytic pelvis: the treatment room's photo of the patient's front, with the skin tattoo the
  therapists set up to and the room's green lasers crossing on it, mapped back onto the
  planning CT's skin by the room camera's calibration (camera.planar). The plan's isocentre,
  the prostate centre where the dose peaks, is the yellow marker, drawn over everything where it
  meets the skin and in the body. Left: the skin with the photo -- the laser cross misses the
  yellow marker by the setup error. Right: the body cut open at the isocentre's coronal plane,
  the 50 Gy+ dose in red round the prostate, the yellow isocentre and a black marker where the
  tattoo, taken as the isocentre's mark, puts it: 10 mm to the patient's left and 8 mm up.
  The photo is a synthetic one (scenes/photos/make_room_photo.py); no patient data.
nodes:
  pelvis: {type: image.phantom, kind: pelvis}
  tf:
    type: transfer.function
    points:   # [HU, red, green, blue, opacity per mm]
      - [-1000, 0.0, 0.0, 0.0, 0.0]
      - [-200, 0.0, 0.0, 0.0, 0.0]
      - [-100, 0.80, 0.65, 0.45, 0.0]
      - [0, 0.75, 0.50, 0.45, 0.002]
      - [60, 0.85, 0.45, 0.40, 0.003]
      - [200, 0.95, 0.90, 0.80, 0.20]
      - [1200, 1.00, 1.00, 0.95, 0.80]
  ct: {type: shader.fragment, file: ../shaders/fragments/sample.glsl, inputs: {volume: pelvis.intensity}}
  gradient: {type: shader.fragment, file: ../shaders/fragments/gradient.glsl, inputs: {volume: pelvis.intensity}}
  classify: {type: shader.fragment, file: ../shaders/fragments/tf1d.glsl, inputs: {value: ct.value, lut: tf}}
  dose: {type: shader.fragment, file: ../shaders/fragments/sample.glsl, inputs: {volume: pelvis.dose}}
  overlay:
    type: shader.fragment
    file: ../shaders/fragments/dose_overlay.glsl
    inputs: {color: classify.color, dose: dose.value}
    params: {threshold: 50, maximum: 78, opacity: 0.08}

  # The room camera, 600 mm in front of the isocentre, as the photo was made for.
  room_photo: {type: image.2d, file: photos/room_front.png}
  room:
    type: camera.planar
    size: [256, 256]
    focal: [405, 405]
    position: [0, -600, -48]
    look_at: [0, 0, -48]
  on_skin:
    type: shader.photo
    base: overlay.tinted
    gradient: gradient.gradient
    labels: pelvis.labels
    label: 1
    opacity: 0.5
    photos: [{image: room_photo, camera: room}]
  shade_skin: {type: shader.fragment, file: ../shaders/fragments/phong.glsl, inputs: {color: on_skin.color, gradient: gradient.gradient}}
  shade_inside: {type: shader.fragment, file: ../shaders/fragments/phong.glsl, inputs: {color: overlay.tinted, gradient: gradient.gradient}}

  # The markers: the plan's isocentre (yellow) and where the tattoo puts it (black), at its depth.
  isocentre: {type: shape.mesh, file: meshes/marker.obj, transform: {translate: [0, -43, -48]}}
  tattoo_mark: {type: shape.mesh, file: meshes/marker.obj, transform: {translate: [10, -43, -40]}}
  on_skin_mark: {type: shape.mesh, file: meshes/marker.obj, transform: {translate: [0, -124.9, -48]}}
  yellow: {type: shader.fragment, file: ../shaders/fragments/surface_color.glsl, params: {rgba: [1.0, 0.85, 0.1, 1.0]}}
  black: {type: shader.fragment, file: ../shaders/fragments/surface_color.glsl, params: {rgba: [0.05, 0.05, 0.08, 1.0]}}
  yellow_lit: {type: shader.fragment, file: ../shaders/fragments/surface_phong.glsl, inputs: {color: yellow.color}}
  black_lit: {type: shader.fragment, file: ../shaders/fragments/surface_phong.glsl, inputs: {color: black.color}}
  isocentre_top: {type: shader.surface, mesh: isocentre, color: yellow_lit.shaded, on_top: true}
  skin_mark_top: {type: shader.surface, mesh: on_skin_mark, color: yellow_lit.shaded, on_top: true}
  tattoo_top: {type: shader.surface, mesh: tattoo_mark, color: black_lit.shaded, on_top: true}

  coronal: {type: shape.plane, point: [0, -43, 0], normal: [0, -1, 0]}   # removes what is in front of the isocentre
  skin: {type: compositor.raycast, volume: pelvis.intensity, color: shade_skin.shaded, step: 0.5, surfaces: [skin_mark_top]}
  inside:
    type: compositor.raycast
    volume: pelvis.intensity
    color: shade_inside.shaded
    step: 0.5
    clip: [coronal]
    cap: 1.5
    surfaces: [isocentre_top, tattoo_top]
  both: {type: compositor.tiles, views: [skin, inside], columns: 2}
output:
  size: [768, 384]
  view: both
  camera: front
  cameras:
    front: {azimuth: 0, elevation: 5, distance: 360, target: [0, -43, -48]}
    close: {azimuth: 0, elevation: 0, distance: 200, target: [0, -43, -48]}
