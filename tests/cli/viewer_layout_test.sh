#!/usr/bin/env bash
# The viewer's layout and saving (GLFW on Xvfb, Mesa): the panels are a column on the left and
# the picture fills the rest, uncovered (--size is the picture's); the camera the user moved is
# saved into the scene with only the changed values, its comments and layout kept.
set -euo pipefail
if [ -z "${DISPLAY:-}" ]; then exec "$(dirname "$0")/../support/with_xvfb.sh" bash "$0" "$@"; fi
mgr=$(realpath "${1:?usage: viewer_layout_test.sh PATH/TO/mgr}")
root=$(pwd)
work=$(mktemp -d)
trap '[ -n "${KEEP:-}" ] || rm -rf "$work"' EXIT
f=$root/shaders/fragments
cat >"$work/scene.yaml" <<YAML
# A pelvis phantom, seen from the front.
mgr: 1
nodes:
  pelvis: {type: image.phantom, kind: pelvis}   # analytic: no data needed
  v: {type: shader.fragment, file: $f/sample.glsl, inputs: {volume: pelvis.intensity}}
  w: {type: shader.fragment, file: $f/window.glsl, inputs: {value: v.value}, params: {center: 40, width: 400}}
  g: {type: shader.fragment, file: $f/grayscale.glsl, inputs: {level: w.windowed}, params: {opacity: 0.2}}
  view: {type: compositor.raycast, volume: pelvis.intensity, color: g.color}
output:
  size: [320, 240]
  view: view
  camera:
    azimuth: 0     # anterior
    elevation: 0
YAML
cat >"$work/script.yaml" <<'YAML'
- idle: true
- view: L
- camera: {fov: 40}
- idle: true
- expect: {error: false}
- screenshot: picture.png
- capture: window.png
- save: saved.yaml
- quit: true
YAML
cd "$work"
"$mgr" view scene.yaml --size 320x240 --no-cache --script script.yaml 2>stderr.txt || { cat stderr.txt; echo "FAIL: the scripted session failed"; exit 1; }
size() { oiiotool --info "$1" | sed -E 's/.*: *([0-9]+) x +([0-9]+),.*/\1x\2/'; }
[ "$(size picture.png)" = "320x240" ] || { echo "FAIL: the picture is $(size picture.png), not the --size 320x240"; exit 1; }
[ "$(size window.png)" = "680x240" ] || { echo "FAIL: the window is $(size window.png), not 320 + the 360-pixel panel column"; exit 1; }
# Right of the panels, the window shows the picture itself; the panel column is not the picture.
oiiotool window.png --cut 320x240+360+0 -o right.png
oiiotool window.png --cut 320x240+0+0 -o left.png
"$mgr" compare right.png picture.png --min-ssim 0.9 || { echo "FAIL: the window's right part is not the picture"; exit 1; }
"$mgr" compare left.png picture.png | awk '{ exit !($2 < 0.8) }' || { echo "FAIL: the panels are not in their own column"; exit 1; }
# Saved: the camera's two changed values, nothing else; the comments stay.
diff scene.yaml saved.yaml > changes.txt || true
grep -q '^> *azimuth: 90     # anterior$' changes.txt || { echo "FAIL: the azimuth was not written in place"; cat changes.txt; exit 1; }
grep -q '^> *fov: 40$' changes.txt || { echo "FAIL: the field of view was not added"; cat changes.txt; exit 1; }
[ "$(grep -c '^[<>]' changes.txt)" = 3 ] || { echo "FAIL: more changed than the camera"; cat changes.txt; exit 1; }
grep -q "^# A pelvis phantom, seen from the front.$" saved.yaml || { echo "FAIL: a comment was lost"; exit 1; }
"$mgr" validate saved.yaml >/dev/null
"$mgr" render saved.yaml --size 320x240 --no-cache -o saved.png
"$mgr" compare saved.png picture.png --min-ssim 0.98 || { echo "FAIL: the saved scene does not render what the viewer showed"; exit 1; }
echo "viewer layout and saving: all checks passed"
