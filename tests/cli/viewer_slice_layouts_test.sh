#!/usr/bin/env bash
# The viewer's slice layouts (GLFW on Xvfb, Mesa): any scene with a volume can be shown four-up
# (its view beside axial, coronal and sagittal slices) or as one slice; a layout's slice is the
# picture a scene's own compositor.slice_view makes; a slice drag moves it; back to the scene's
# view the picture is the first one again; saving writes nothing of the layout; a scene
# without a volume says why it has no slices.
set -euo pipefail
if [ -z "${DISPLAY:-}" ]; then exec "$(dirname "$0")/../support/with_xvfb.sh" bash "$0" "$@"; fi
mgr=$(realpath "${1:?usage: viewer_slice_layouts_test.sh PATH/TO/mgr}")
root=$(pwd)
work=$(mktemp -d)
trap '[ -n "${KEEP:-}" ] || rm -rf "$work"' EXIT
f=$root/shaders/fragments
cat >"$work/scene.yaml" <<YAML
# A pelvis phantom, ray cast.
mgr: 1
nodes:
  pelvis: {type: image.phantom, kind: pelvis}
  tf: {type: transfer.function, points: [[-1000, 0, 0, 0, 0], [0, 0.8, 0.5, 0.4, 0.02], [1000, 1, 1, 0.9, 0.2]]}
  v: {type: shader.fragment, file: $f/sample.glsl, inputs: {volume: pelvis.intensity}}
  c: {type: shader.fragment, file: $f/tf1d.glsl, inputs: {value: v.value, lut: tf}}
  view: {type: compositor.raycast, volume: pelvis.intensity, color: c.color}
output: {view: view}
YAML
# The axial layout by hand: the phantom's CT window (HU: 40 / 400), greyscale, opaque.
cat >"$work/axial.yaml" <<YAML
mgr: 1
nodes:
  pelvis: {type: image.phantom, kind: pelvis}
  v: {type: shader.fragment, file: $f/sample.glsl, inputs: {volume: pelvis.intensity}}
  w: {type: shader.fragment, file: $f/window.glsl, inputs: {value: v.value}, params: {center: 40, width: 400}}
  g: {type: shader.fragment, file: $f/grayscale.glsl, inputs: {level: w.windowed}, params: {opacity: 1.0, ramp: false}}
  axial: {type: compositor.slice_view, volume: pelvis.intensity, orientation: axial, color: g.color}
output: {view: axial}
YAML
cat >"$work/script.yaml" <<'YAML'
- idle: true
- screenshot: scene.png
- layout: four_up
- idle: true
- expect: {error: false}
- screenshot: four.png
- layout: axial
- idle: true
- screenshot: axial.png
- slice_drag: {x: 0.5, y: 0.5, pixels: 30}
- idle: true
- screenshot: moved.png
- layout: coronal
- idle: true
- screenshot: coronal.png
- save: saved.yaml
- layout: scene
- idle: true
- screenshot: back.png
- quit: true
YAML
cd "$work"
"$mgr" view scene.yaml --size 240x180 --no-cache --script script.yaml 2>stderr.txt || { cat stderr.txt; echo "FAIL: the scripted session failed"; exit 1; }
ssim() { "$mgr" compare "$1" "$2" | awk '{ print $2 }'; }
below() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a < b) }'; }
"$mgr" render axial.yaml --size 240x180 --no-cache -o axial-scene.png
"$mgr" compare axial.png axial-scene.png --min-ssim 0.99 || { echo "FAIL: the axial layout is not the scene's own axial slice view"; exit 1; }
below "$(ssim axial.png moved.png)" 0.95 || { echo "FAIL: the slice drag did not move the axial slice"; exit 1; }
below "$(ssim axial.png coronal.png)" 0.9 || { echo "FAIL: the coronal layout shows the axial slice"; exit 1; }
below "$(ssim scene.png four.png)" 0.9 || { echo "FAIL: four-up shows the scene's view alone"; exit 1; }
# Four-up: the scene's view at the top left, and four tiles with something in each.
for tile in 120x90+0+0 120x90+120+0 120x90+0+90 120x90+120+90; do
    oiiotool four.png --cut "$tile" -o tile.png
    oiiotool --stats tile.png | grep "Stats Max" | grep -qv "Stats Max: 0 0 0" || { echo "FAIL: the four-up tile $tile is black"; exit 1; }
done
"$mgr" compare scene.png back.png --min-ssim 0.999 || { echo "FAIL: back to the scene's layout, the picture is not the first one"; exit 1; }
cmp -s scene.yaml saved.yaml || { diff scene.yaml saved.yaml; echo "FAIL: the layout's nodes or its slice drag were saved into the scene"; exit 1; }
# No volume, no slices: the error says so and the scene's picture stays.
cat >surface.yaml <<YAML
mgr: 1
nodes:
  ball: {type: shape.mesh, labels: pelvis.labels, label: 3}
  pelvis: {type: image.phantom, kind: pelvis}
  white: {type: shader.fragment, file: $f/surface_color.glsl}
  skin: {type: shader.surface, mesh: ball, color: white.color}
  view: {type: compositor.surface, surfaces: [skin]}
output: {view: view}
YAML
cat >nolayout.yaml <<'YAML'
- idle: true
- layout: axial
- idle: true
- expect: {error: true, contains: "the axial layout shows slices of a volume, and none feeds this view"}
- quit: true
YAML
"$mgr" view surface.yaml --size 160x120 --no-cache --script nolayout.yaml 2>stderr.txt || { cat stderr.txt; echo "FAIL: a layout without a volume"; exit 1; }
printf -- '- layout: diagonal\n' > bad.yaml
code=0; "$mgr" view scene.yaml --size 160x120 --no-cache --script bad.yaml 2>stderr.txt || code=$?
[ "$code" -eq 2 ] && grep -q "bad.yaml:1:.*layout: expected one of scene, four_up, axial, coronal, sagittal" stderr.txt ||
    { cat stderr.txt; echo "FAIL: an unknown layout in a script: exit $code"; exit 1; }
echo "viewer slice layouts: all checks passed"
