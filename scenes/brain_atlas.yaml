# yaml-language-server: $schema=../schemas/editor.schema.json
mgr: 1
doc: >
  Atlas-like appearance from a sparse segmentation (the seed's Figs. 61, 70, 71): Colin27's T1
  (mricron-data's ch2better) ray cast as faint tissue, with deep grey matter of the left side
  from the AAL atlas drawn solid by region rules -- the caudate (fitted as a tube) with fibres
  that run along it and the putamen (a slab) with onion bands through its thickness, both in
  their own object coordinates, and the thalamus (its AAL label only, no model) with lobules
  fixed in world space. A coronal clip cuts the brain open in front of the structures, so
  their textures show on the cut faces, lit as caps and bumped by a fine grain. The view
  `transfer` is colour transfer: the atlas, painted by AAL's colours, read into a patient
  deformed from it by a known field through the two catalogs (left the atlas, right the
  patient). The view `atlas` (camera `atlas`) puts the atlas in one layout: the structures
  with a window cut into the putamen by its own coordinates, beside linked axial, coronal and
  sagittal slices with the AAL objects painted and the JHU white-matter atlas outlined; `plain`
  is the same cut with the T1's transfer function alone. Run tools/fetch-data.sh first.
nodes:
  t1: {type: image.volume, file: ../data/mricron/ch2better.nii.gz}
  aal:
    type: image.labels
    file: ../data/mricron/aal.nii.gz
    table: ../data/mricron/aal.nii.txt

  # Faint tissue everywhere, lit by the T1's gradient.
  brain_tf:
    type: transfer.function
    points:   # [value, red, green, blue, opacity per mm]
      - [0, 0.0, 0.0, 0.0, 0.0]
      - [25, 0.0, 0.0, 0.0, 0.0]
      - [55, 0.55, 0.45, 0.40, 0.001]
      - [85, 0.90, 0.80, 0.70, 0.003]
      - [130, 1.00, 0.95, 0.90, 0.006]
  t1_value: {type: shader.fragment, file: ../shaders/fragments/sample.glsl, inputs: {volume: t1}}
  t1_gradient_volume: {type: image.gradient, source: t1}
  t1_gradient: {type: shader.fragment, file: ../shaders/fragments/sample_vector.glsl, inputs: {volume: t1_gradient_volume}}
  tissue: {type: shader.fragment, file: ../shaders/fragments/tf1d.glsl, inputs: {value: t1_value.value, lut: brain_tf}}

  # The models and their catalog: what model-space textures read.
  caudate: {type: shape.medial, fit: {labels: aal, label: 71, kind: tube}}
  putamen: {type: shape.medial, fit: {labels: aal, label: 73, kind: slab}}
  catalog: {type: catalog.scene, shapes: [caudate, putamen], reference: aal}

  # The textures, made once (disk-cached).
  muscle:
    type: texture.procedural
    kind: fibres
    cells: 8
    colors: [[0.45, 0.12, 0.10, 1], [0.95, 0.55, 0.45, 1]]
  layers:
    type: texture.procedural
    kind: bands
    cells: 3
    colors: [[0.55, 0.35, 0.10, 1], [1.0, 0.85, 0.45, 1]]
  lobules:
    type: texture.procedural
    kind: blobs
    cells: 5
    colors: [[0.35, 0.45, 0.75, 1], [0.80, 0.88, 1.0, 1]]

  look:
    type: shader.rules
    base: tissue.color
    x2u: catalog.x2u
    labels: aal
    rules:
      - {object: 1, texture: muscle, mapping: model, transform: {scale: [1, 2, 1]}, opacity: 1.0}    # caudate
      - {object: 2, texture: layers, mapping: model, opacity: 1.0}                                   # putamen
      - {label: 77, texture: lobules, transform: {scale: 0.04}, opacity: 1.0}                         # thalamus L, world space
  # The cut face bumped by a fine grain fixed in the world (the seed's Programs 8-9): only
  # caps, so the tissue's own boundaries keep their gradient.
  grain: {type: texture.procedural, kind: noise, cells: 6, octaves: 2, size: 48}
  relief:
    type: shader.fragment
    file: ../shaders/fragments/bump.glsl
    inputs: {gradient: t1_gradient.value, solid: grain}
    params: {transform: {scale: 0.08}, strength: 3, boundaries: false}
  lit:
    type: shader.fragment
    file: ../shaders/fragments/phong.glsl
    inputs: {color: look.color, gradient: relief.bumped_gradient, cut_normal: relief.bumped_cut_normal}
    params: {min_gradient: 20}

  # Colour transfer (the seed's Program 13, Figs. 92-93): a "patient" made from Colin27 by a
  # known smooth field (4 mm waves), its caudate, putamen and thalamus fitted on its own warped
  # labels like the atlas's models; the atlas painted by AAL's colours (image.colorize), read
  # into the patient through the two catalogs: the patient's (u, v, t), then the atlas's u2x.
  # bench/transfer_bench.cpp measures it against the known answer (docs/appearance.md).
  thalamus: {type: shape.medial, fit: {labels: aal, label: 77, kind: slab}}
  atlas_catalog: {type: catalog.scene, shapes: [caudate, putamen, thalamus], reference: aal}
  wave: {type: image.field, wave: {over: aal, amplitude: 4, wavelength: 60, spacing: 3}}
  patient: {type: image.warp, volume: t1, labels: aal, field: wave}
  patient_caudate: {type: shape.medial, fit: {labels: patient.labels, label: 71, kind: tube, like: caudate}}
  patient_putamen: {type: shape.medial, fit: {labels: patient.labels, label: 73, kind: slab, like: putamen}}
  patient_thalamus: {type: shape.medial, fit: {labels: patient.labels, label: 77, kind: slab, like: thalamus}}
  patient_catalog: {type: catalog.scene, shapes: [patient_caudate, patient_putamen, patient_thalamus], reference: patient.labels}
  painted: {type: image.colorize, volume: t1, labels: aal, window: {center: 70, width: 110}, strength: 0.75}

  # Left: the atlas's axial slice, its three objects in their painted colours; right: the
  # patient's slice at the same height, the painted atlas transferred into its objects.
  t1_grey: {type: shader.fragment, file: ../shaders/fragments/window.glsl, inputs: {value: t1_value.value}, params: {center: 70, width: 110}}
  atlas_grey: {type: shader.fragment, file: ../shaders/fragments/grayscale.glsl, inputs: {level: t1_grey.windowed}, params: {opacity: 1.0, ramp: false}}
  atlas_painted:
    type: shader.rules
    base: atlas_grey.color
    x2u: atlas_catalog
    rules:
      - {object: 1, image: {volume: painted}}
      - {object: 2, image: {volume: painted}}
      - {object: 3, image: {volume: painted}}
  patient_value: {type: shader.fragment, file: ../shaders/fragments/sample.glsl, inputs: {volume: patient.volume}}
  patient_window: {type: shader.fragment, file: ../shaders/fragments/window.glsl, inputs: {value: patient_value.value}, params: {center: 70, width: 110}}
  patient_grey: {type: shader.fragment, file: ../shaders/fragments/grayscale.glsl, inputs: {level: patient_window.windowed}, params: {opacity: 1.0, ramp: false}}
  transferred:
    type: shader.rules
    base: patient_grey.color
    x2u: patient_catalog
    rules:
      - {object: 1, source: {catalog: atlas_catalog, volume: painted}}
      - {object: 2, source: {catalog: atlas_catalog, volume: painted}}
      - {object: 3, source: {catalog: atlas_catalog, volume: painted}}
  atlas_slice: {type: compositor.slice_view, volume: t1, orientation: axial, location: 8, color: atlas_painted.color}
  patient_slice: {type: compositor.slice_view, volume: patient.volume, orientation: axial, location: 8, color: transferred.color}
  transfer: {type: compositor.tiles, views: [atlas_slice, patient_slice], columns: 2}

  front: {type: shape.plane, orientation: coronal, position: 2, flip: true}
  # View `plain`: the same cut with the T1's transfer function alone, lit (the seed's untextured
  # view of the base modality; the benchmark's baseline).
  plain_lit:
    type: shader.fragment
    file: ../shaders/fragments/phong.glsl
    inputs: {color: tissue.color, gradient: t1_gradient.value}
    params: {min_gradient: 20}
  plain:
    type: compositor.raycast
    volume: t1
    color: plain_lit.shaded
    step: 0.5
    clip: [front]
    cap: 1.5

  # View `atlas`: the atlas in one view (four tiles). The textured structures, unclipped, with a
  # window cut into the putamen by its own coordinates (u 0.25-0.75, v 0.05-0.45, t 0.4-1: its
  # lateral top sheet; the floor bumped), standing on the axial plane, beside linked slices:
  # axial, coronal and sagittal slice views of three shape.plane nodes. Each slice draws where
  # the other two cross it (yellow lines), and the axial plane is drawn in the 3D tile with
  # both lines on it, so dragging a slice in the viewer moves its line in every other tile. The
  # slices show the T1 with the AAL objects painted and the JHU white-matter atlas outlined
  # (cyan).
  jhu:
    type: image.labels
    file: ../data/mricron/JHU-WhiteMatter-labels-1mm.nii.gz
    table: ../data/mricron/JHU-WhiteMatter-labels-1mm.nii.txt
  window_cut:
    type: shader.fragment
    file: ../shaders/fragments/catalog_window.glsl
    inputs: {color: look.color, x2u: catalog.x2u}
    params: {object: 2, u: [0.25, 0.75], v: [0.05, 0.45], t: [0.4, 1.0], cap: 1.5}
  window_relief:
    type: shader.fragment
    file: ../shaders/fragments/bump.glsl
    inputs: {gradient: t1_gradient.value, solid: grain, cut_normal: window_cut.cap_normal}
    params: {transform: {scale: 0.08}, strength: 3, boundaries: false}
  window_lit:
    type: shader.fragment
    file: ../shaders/fragments/phong.glsl
    inputs: {color: window_cut.windowed, gradient: window_relief.bumped_gradient, cut_normal: window_relief.bumped_cut_normal}
    params: {min_gradient: 20}
  white_matter:
    type: shader.fragment
    file: ../shaders/fragments/label_outline.glsl
    inputs: {color: atlas_painted.color, labels: jhu}
    params: {width: 0.6, line: [0.2, 0.9, 1.0, 1.0]}
  axial: {type: shape.plane, orientation: axial, position: -4}
  coronal: {type: shape.plane, orientation: coronal, position: 2}
  sagittal: {type: shape.plane, orientation: sagittal, position: 24}
  # Each slice's colour: the other two planes' lines over the atlas.
  on_axial_c: {type: shader.fragment, file: ../shaders/fragments/plane_line.glsl, inputs: {color: white_matter.outlined, plane: coronal}}
  on_axial: {type: shader.fragment, file: ../shaders/fragments/plane_line.glsl, inputs: {color: on_axial_c.lined, plane: sagittal}}
  on_coronal_a: {type: shader.fragment, file: ../shaders/fragments/plane_line.glsl, inputs: {color: white_matter.outlined, plane: axial}}
  on_coronal: {type: shader.fragment, file: ../shaders/fragments/plane_line.glsl, inputs: {color: on_coronal_a.lined, plane: sagittal}}
  on_sagittal_a: {type: shader.fragment, file: ../shaders/fragments/plane_line.glsl, inputs: {color: white_matter.outlined, plane: axial}}
  on_sagittal: {type: shader.fragment, file: ../shaders/fragments/plane_line.glsl, inputs: {color: on_sagittal_a.lined, plane: coronal}}
  axial_in_3d: {type: shader.plane, plane: axial, volume: t1, color: on_axial.lined}
  atlas_3d:
    type: compositor.raycast
    volume: t1
    color: window_lit.shaded
    step: 0.5
    surfaces: [axial_in_3d]
  axial_slice: {type: compositor.slice_view, volume: t1, plane: axial, color: on_axial.lined}
  coronal_slice: {type: compositor.slice_view, volume: t1, plane: coronal, color: on_coronal.lined}
  sagittal_slice: {type: compositor.slice_view, volume: t1, plane: sagittal, color: on_sagittal.lined}
  atlas: {type: compositor.tiles, views: [atlas_3d, axial_slice, coronal_slice, sagittal_slice], columns: 2}
  view:
    type: compositor.raycast
    volume: t1
    color: lit.shaded
    step: 0.5
    clip: [front]
    cap: 1.5
output:
  size: [512, 512]
  view: view
  camera: {azimuth: 25, elevation: 20, distance: 150, target: [16, 2, 6]}
  cameras:
    atlas: {azimuth: 60, elevation: 25, distance: 120, target: [20, -4, 6]}   # for the view atlas
