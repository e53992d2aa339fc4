# yaml-language-server: $schema=../schemas/editor.schema.json
mgr: 1
doc: >
  Deep grey matter as the seed draws it inside anatomy: the left caudate (a tube) and the left
  putamen (a slab) fitted from the AAL atlas, each shown as its medial boundary surface (t = 1,
  Gooch tone with contour lines, translucent) and two onion-skin layers inside it (t = 0.9 and
  0.8, the seed's Program 1), drawn inside the ray-cast Colin27 T1 (mricron-data's ch2better).
  The translucent layers are depth-peeled and composited in depth order with the brain's
  samples between them. Run tools/fetch-data.sh first.
nodes:
  t1: {type: image.volume, file: ../data/mricron/ch2better.nii.gz}
  aal:
    type: image.labels
    file: ../data/mricron/aal.nii.gz
    table: ../data/mricron/aal.nii.txt

  # The brain: faint tissue, so that the structures inside show through.
  brain_tf:
    type: transfer.function
    points:   # [value, red, green, blue, opacity per mm]
      - [0, 0.0, 0.0, 0.0, 0.0]
      - [25, 0.0, 0.0, 0.0, 0.0]
      - [55, 0.55, 0.45, 0.40, 0.0015]
      - [85, 0.90, 0.80, 0.70, 0.004]
      - [130, 1.00, 0.95, 0.90, 0.008]
  t1_value: {type: shader.fragment, file: ../shaders/fragments/sample.glsl, inputs: {volume: t1}}
  t1_gradient: {type: shader.fragment, file: ../shaders/fragments/gradient.glsl, inputs: {volume: t1}}
  brain_color: {type: shader.fragment, file: ../shaders/fragments/tf1d.glsl, inputs: {value: t1_value.value, lut: brain_tf}}
  brain_lit:
    type: shader.fragment
    file: ../shaders/fragments/phong.glsl
    inputs: {color: brain_color.color, gradient: t1_gradient.gradient}
    params: {min_gradient: 20}

  # The models, fitted once; their boundaries and onion layers.
  caudate: {type: shape.medial, fit: {labels: aal, label: 71, kind: tube}}
  putamen: {type: shape.medial, fit: {labels: aal, label: 73, kind: slab}}
  caudate_09: {type: shape.onion, medial: caudate.medial, t: 0.9}
  caudate_08: {type: shape.onion, medial: caudate.medial, t: 0.8}
  putamen_09: {type: shape.onion, medial: putamen.medial, t: 0.9}
  putamen_08: {type: shape.onion, medial: putamen.medial, t: 0.8}

  # Shading: Gooch tone in each structure's colour, contour lines on the boundaries.
  caudate_base: {type: shader.fragment, file: ../shaders/fragments/surface_color.glsl, params: {rgba: [0.35, 0.55, 0.95, 1]}}
  putamen_base: {type: shader.fragment, file: ../shaders/fragments/surface_color.glsl, params: {rgba: [0.95, 0.55, 0.25, 1]}}
  caudate_tone:
    type: shader.fragment
    file: ../shaders/fragments/surface_gooch.glsl
    inputs: {color: caudate_base.color}
    params: {cool: [0.0, 0.0, 0.35], warm: [0.35, 0.3, 0.0], alpha: 0.6, beta: 0.6}
  putamen_tone:
    type: shader.fragment
    file: ../shaders/fragments/surface_gooch.glsl
    inputs: {color: putamen_base.color}
    params: {cool: [0.0, 0.0, 0.35], warm: [0.35, 0.3, 0.0], alpha: 0.6, beta: 0.6}
  caudate_outline:
    type: shader.fragment
    file: ../shaders/fragments/surface_contour.glsl
    inputs: {color: caudate_tone.shaded}
    params: {width: 2.0, line: [0.05, 0.05, 0.25, 1]}
  putamen_outline:
    type: shader.fragment
    file: ../shaders/fragments/surface_contour.glsl
    inputs: {color: putamen_tone.shaded}
    params: {width: 2.0, line: [0.3, 0.08, 0.0, 1]}

  caudate_skin: {type: shader.surface, mesh: caudate.surface, color: caudate_outline.outlined, opacity: 0.3}
  caudate_layer_09: {type: shader.surface, mesh: caudate_09, color: caudate_tone.shaded, opacity: 0.35}
  caudate_layer_08: {type: shader.surface, mesh: caudate_08, color: caudate_tone.shaded, opacity: 0.6}
  putamen_skin: {type: shader.surface, mesh: putamen.surface, color: putamen_outline.outlined, opacity: 0.3}
  putamen_layer_09: {type: shader.surface, mesh: putamen_09, color: putamen_tone.shaded, opacity: 0.35}
  putamen_layer_08: {type: shader.surface, mesh: putamen_08, color: putamen_tone.shaded, opacity: 0.6}

  view:
    type: compositor.raycast
    volume: t1
    color: brain_lit.shaded
    step: 0.5
    surfaces: [caudate_skin, caudate_layer_09, caudate_layer_08, putamen_skin, putamen_layer_09, putamen_layer_08]
    peels: 8
output:
  size: [512, 512]
  view: view
  camera: {azimuth: 110, elevation: 30, distance: 240, target: [18, 0, 6]}
