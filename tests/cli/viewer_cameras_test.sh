#!/usr/bin/env bash
# The viewer's named cameras and camera paths (GLFW on Xvfb, Mesa): a script picks a posed
# camera by name and plays a path; each picture is what `mgr render --camera` / `--path` draws
# for the same camera; saving after choosing a named camera writes `camera: NAME`.
set -euo pipefail
if [ -z "${DISPLAY:-}" ]; then exec "$(dirname "$0")/../support/with_xvfb.sh" bash "$0" "$@"; fi
mgr=$(realpath "${1:?usage: viewer_cameras_test.sh PATH/TO/mgr}")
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
  view: {type: compositor.raycast, volume: pelvis.intensity, color: g.color}
output:
  size: [320, 240]
  view: view
  camera: {azimuth: 0}
  cameras:
    inside: {position: [0, -60, 20], look_at: [0, 40, 0], up: [0, 0, 1], fov: 70}
  paths:
    sweep:
      frames: 5
      keys:
        - {camera: {azimuth: 0}}
        - {camera: inside}
YAML
cat >"$work/script.yaml" <<'YAML'
- idle: true
- camera: inside
- idle: true
- screenshot: inside.png
- path: sweep
- idle: true
- screenshot: path_end.png
- camera: inside
- save: saved.yaml
- quit: true
YAML
cd "$work"
"$mgr" view scene.yaml --size 320x240 --no-cache --script script.yaml 2>stderr.txt || { cat stderr.txt; echo "FAIL: the scripted session failed"; exit 1; }
"$mgr" render scene.yaml --size 320x240 --no-cache --camera inside -o rendered_inside.png >/dev/null
"$mgr" render scene.yaml --size 320x240 --no-cache --path sweep --frames 4:5 -o rendered_path.png >/dev/null
"$mgr" render scene.yaml --size 320x240 --no-cache -o front.png >/dev/null
"$mgr" compare inside.png rendered_inside.png --min-ssim 0.97 || { echo "FAIL: the named camera is not mgr render --camera's"; exit 1; }
"$mgr" compare path_end.png rendered_path_0004.png --min-ssim 0.97 || { echo "FAIL: the path's last frame is not mgr render --path's"; exit 1; }
"$mgr" compare inside.png front.png | awk '{ exit !($2 < 0.9) }' || { echo "FAIL: the posed camera shows what the orbit does"; exit 1; }
grep -q '^  camera: inside$' saved.yaml || { echo "FAIL: the chosen camera was not saved by name"; cat saved.yaml; exit 1; }
"$mgr" validate saved.yaml >/dev/null
echo "viewer cameras and paths: all checks passed"
