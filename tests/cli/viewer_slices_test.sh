#!/usr/bin/env bash
# The viewer with a four-up layout (GLFW on Xvfb, Mesa): a 3D view with a cut plane and three
# slice views. Dragging in the coronal slice moves the plane both show: the picture changes, the
# saved scene has the plane's new position, the 3D view's cut plane moved with it, and so did the
# crossing line the axial slice draws where that plane cuts it (plane_line: linked slices).
set -euo pipefail
if [ -z "${DISPLAY:-}" ]; then exec "$(dirname "$0")/../support/with_xvfb.sh" bash "$0" "$@"; fi
mgr=$(realpath "${1:?usage: viewer_slices_test.sh PATH/TO/mgr}")
root=$(pwd)
work=$(mktemp -d)
trap '[ -n "${KEEP:-}" ] || rm -rf "$work"' EXIT
f=$root/shaders/fragments
cat >"$work/scene.yaml" <<YAML
mgr: 1
nodes:
  pelvis: {type: image.phantom, kind: pelvis}
  v: {type: shader.fragment, file: $f/sample.glsl, inputs: {volume: pelvis.intensity}}
  w: {type: shader.fragment, file: $f/window.glsl, inputs: {value: v.value}, params: {center: 40, width: 400}}
  g: {type: shader.fragment, file: $f/grayscale.glsl, inputs: {level: w.windowed}, params: {opacity: 1.0, ramp: false}}
  faint: {type: shader.fragment, file: $f/grayscale.glsl, inputs: {level: w.windowed}, params: {opacity: 0.02}}
  mid: {type: shape.plane, orientation: coronal, position: 0}
  section: {type: shader.plane, plane: mid, volume: pelvis.intensity, color: g.color}
  three_d: {type: compositor.raycast, volume: pelvis.intensity, color: faint.color, surfaces: [section]}
  crossing: {type: shader.fragment, file: $f/plane_line.glsl, inputs: {color: g.color, plane: mid}, params: {width: 2.0}}
  axial: {type: compositor.slice_view, volume: pelvis.intensity, orientation: axial, color: crossing.lined}
  coronal: {type: compositor.slice_view, volume: pelvis.intensity, plane: mid, color: g.color}
  sagittal: {type: compositor.slice_view, volume: pelvis.intensity, orientation: sagittal, color: g.color}
  four: {type: compositor.tiles, views: [three_d, axial, coronal, sagittal]}
output: {size: [320, 240], view: four, camera: {azimuth: 30, elevation: 20}}
YAML
cat >"$work/script.yaml" <<'YAML'
- idle: true
- expect: {error: false}
- screenshot: a.png
- slice_drag: {x: 0.25, y: 0.75, pixels: 30}   # in the coronal slice: its plane moves back
- idle: true
- expect: {error: false}
- screenshot: b.png
- save: saved.yaml
- quit: true
YAML
cd "$work"
"$mgr" view scene.yaml --size 320x240 --no-cache --script script.yaml 2>stderr.txt || { cat stderr.txt; echo "the scripted session failed"; exit 1; }
"$mgr" compare a.png b.png | awk '{ exit !($2 < 0.995) }' || { echo "FAIL: dragging the slice did not change the picture"; exit 1; }
grep -q "mid:.*position: [1-9]" saved.yaml || grep -A3 "^  mid:" saved.yaml | grep -q "position: [1-9]" ||
    { echo "FAIL: the saved scene lacks the plane's new position"; cat saved.yaml; exit 1; }
# The 3D view's cut plane moved too: render its tile alone from the saved scene and the first.
"$mgr" render scene.yaml --view three_d --size 160x120 --no-cache -o before.png
"$mgr" render saved.yaml --view three_d --size 160x120 --no-cache -o after.png
"$mgr" compare before.png after.png | awk '{ exit !($2 < 0.995) }' || { echo "FAIL: the 3D view's cut plane did not move"; exit 1; }
# The axial slice shows nothing of the plane but its crossing line: that line moved.
"$mgr" render scene.yaml --view axial --size 160x120 --no-cache -o axial_before.png
"$mgr" render saved.yaml --view axial --size 160x120 --no-cache -o axial_after.png
"$mgr" compare axial_before.png axial_after.png | awk '{ exit !($2 < 0.999) }' || { echo "FAIL: the axial slice's crossing line did not move"; exit 1; }
"$mgr" render scene.yaml --view axial --size 160x120 --no-cache --set crossing.params.width=0.01 -o axial_plain.png
"$mgr" compare axial_before.png axial_plain.png | awk '{ exit !($2 < 0.999) }' || { echo "FAIL: the axial slice draws no crossing line"; exit 1; }
echo "viewer session with slices: all checks passed"
