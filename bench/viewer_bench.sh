#!/usr/bin/env bash
# The viewer on the CT head in an 800 x 600 window under Xvfb: frame rate while dragging, and
# the time from a file edit to the first new frame (GLSL edit, transfer-function edit) and to
# the full-quality frame. Numbers, not verdicts: docs/benchmarks.md.
#   bench/viewer_bench.sh [PATH/TO/mgr]    (needs tools/fetch-data.sh)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
mgr=$(realpath "${1:-$root/build/mgr}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sed -e "s|\.\./|$root/|g" -e "s|$root/shaders/fragments/phong.glsl|phong.glsl|" "$root/scenes/ct_head.yaml" >"$work/scene.yaml"
cp "$root/shaders/fragments/phong.glsl" "$work/phong.glsl"
sed 's|float lit = ambient + diffuse \* max(dot(n, l), 0.0);|float lit = ambient + diffuse * max(dot(n, l), 0.0) * 0.8;|' \
    "$work/phong.glsl" >"$work/phong_edit.glsl"
sed 's|- \[250, 0.95, 0.90, 0.80, 0.40\]|- [250, 0.95, 0.80, 0.60, 0.30]|' "$work/scene.yaml" >"$work/tf_edit.yaml"
sed 's|- \[250, 0.95, 0.90, 0.80, 0.40\]|- [250, 0.95, 0.80, 0.60, 0.30|' "$work/scene.yaml" >"$work/tf_broken.yaml"
sed 's|float lit = ambient|float lit = ambiant|' "$work/phong.glsl" >"$work/phong_broken.glsl"
cat >"$work/script.yaml" <<'YAML'
- idle: true
- drag: {frames: 60, azimuth: 90}
- idle: true
- drag: {frames: 60, azimuth: 90}
- idle: true
- write: {file: phong.glsl, from: phong_edit.glsl}
- idle: true
- replace: {file: scene.yaml, from: tf_edit.yaml}
- idle: true
- screenshot: edited.png
- replace: {file: scene.yaml, from: tf_broken.yaml}
- idle: true
- expect: {error: true, contains: "scene.yaml:"}
- replace: {file: scene.yaml, from: tf_edit.yaml}
- idle: true
- expect: {error: false}
- write: {file: phong.glsl, from: phong_broken.glsl}
- idle: true
- expect: {error: true, contains: "phong.glsl:27:"}
- write: {file: phong.glsl, from: phong_edit.glsl}
- idle: true
- expect: {error: false}
- screenshot: recovered.png
- quit: true
YAML
cd "$work"
"$root/tests/support/with_xvfb.sh" "$mgr" view scene.yaml --size 800x600 --script script.yaml 2>&1 |
    grep -E "drag:|edit to|changed|error|expectation" | sed "s|$work/||"
"$mgr" compare edited.png recovered.png
