#!/usr/bin/env bash
# The viewer moves and scales a flashlight with the mouse (GLFW on Xvfb, Mesa): Ctrl + drag and
# Ctrl + wheel, scripted. The hole moves in the picture, and the saved scene has the new centre
# (moved toward +x, the right seen from the front) and a larger radius.
set -euo pipefail
if [ -z "${DISPLAY:-}" ]; then exec "$(dirname "$0")/../support/with_xvfb.sh" bash "$0" "$@"; fi
mgr=$(realpath "${1:?usage: viewer_flashlight_test.sh PATH/TO/mgr}")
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
  g: {type: shader.fragment, file: $f/grayscale.glsl, inputs: {level: w.windowed}, params: {opacity: 0.2}}
  torch: {type: shape.flashlight, center: [0, -40, -40], radius: 30}
  view: {type: compositor.raycast, volume: pelvis.intensity, color: g.color, important: [torch]}
output: {size: [320, 240], view: view, camera: {azimuth: 0, elevation: 0}}
YAML
cat >"$work/script.yaml" <<'YAML'
- idle: true
- expect: {error: false}
- screenshot: a.png
- flashlight: {dx: 40, dy: 0}
- idle: true
- screenshot: b.png
- flashlight: {wheel: 3}
- idle: true
- expect: {error: false}
- screenshot: c.png
- save: saved.yaml
- quit: true
YAML
cd "$work"
"$mgr" view scene.yaml --size 320x240 --no-cache --script script.yaml 2>stderr.txt || { cat stderr.txt; echo "the scripted session failed"; exit 1; }
"$mgr" compare a.png b.png | awk '{ exit !($2 < 0.995) }' || { echo "FAIL: moving the flashlight did not change the picture"; exit 1; }
"$mgr" compare b.png c.png | awk '{ exit !($2 < 0.995) }' || { echo "FAIL: scaling the flashlight did not change the picture"; exit 1; }
python3 - saved.yaml <<'PY' || { echo "FAIL: the saved scene lacks the flashlight's new centre and radius"; cat saved.yaml; exit 1; }
import re, sys
text = open(sys.argv[1]).read()
line = next(l for l in text.splitlines() if l.strip().startswith("torch:"))
centre = [float(x) for x in re.search(r"center: \[([^\]]*)\]", line).group(1).split(",")]
radius = float(re.search(r"radius: ([0-9.e+-]+)", line).group(1))
assert centre[0] > 5, centre           # moved right (+x seen from the front, azimuth 0)
assert abs(centre[2] + 40) < 1, centre  # a horizontal drag keeps the height
assert abs(radius - 30 * 1.1 ** 3) < 0.1, radius
PY
# The camera panel's standard views: L puts the camera on the patient's left (azimuth 90), as
# `mgr render` does with that azimuth; the field of view is the panel's too.
cat >"$work/views.yaml" <<'YAML'
- idle: true
- view: L
- camera: {fov: 40}
- idle: true
- screenshot: left.png
- view: S
- idle: true
- screenshot: top.png
- quit: true
YAML
"$mgr" view scene.yaml --size 320x240 --no-cache --script views.yaml 2>stderr.txt || { cat stderr.txt; echo "the camera session failed"; exit 1; }
"$mgr" render scene.yaml --size 320x240 --no-cache -o left_render.png --set output.camera.azimuth=90 --set output.camera.fov=40
"$mgr" compare left.png left_render.png --min-ssim 0.98 || { echo "FAIL: the L view is not the render from the left"; exit 1; }
"$mgr" render scene.yaml --size 320x240 --no-cache -o top_render.png --set output.camera.elevation=89 --set output.camera.fov=40
"$mgr" compare top.png top_render.png --min-ssim 0.98 || { echo "FAIL: the S view is not the render from above"; exit 1; }
echo "viewer session with a flashlight and the camera panel: all checks passed"
