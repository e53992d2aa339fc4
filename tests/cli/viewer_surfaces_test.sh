#!/usr/bin/env bash
# The viewer with surfaces (GLFW on Xvfb, Mesa): its window shows what `mgr render` makes of a
# scene with a mesh layer in the ray-cast volume, and a surface fragment's GLSL edited on disk
# reloads as a volume fragment's does: a broken edit keeps the last picture and names the
# .glsl line, a good one changes the picture.
set -euo pipefail
if [ -z "${DISPLAY:-}" ]; then exec "$(dirname "$0")/../support/with_xvfb.sh" bash "$0" "$@"; fi
mgr=$(realpath "${1:?usage: viewer_surfaces_test.sh PATH/TO/mgr}")
root=$(pwd)
work=$(mktemp -d)
trap '[ -n "${KEEP:-}" ] || rm -rf "$work"' EXIT

# The pelvis phantom ray cast faintly, with its bone as a lit surface whose shade fragment is a
# local copy that the session edits.
sed -e "s|\.\./shaders/|$root/shaders/|" -e 's|0.95, 0.90, 0.80, 0.20\]|0.95, 0.90, 0.80, 0.01]|' -e 's|1.00, 1.00, 0.95, 0.80\]|1.00, 1.00, 0.95, 0.02]|' \
    scenes/phantom_pelvis.yaml | sed '/^  view:/d; /^output:/,$d' >"$work/scene.yaml"
cat >>"$work/scene.yaml" <<YAML
  bone: {type: shape.mesh, labels: pelvis.labels, label: 2}
  ivory: {type: shader.fragment, file: $root/shaders/fragments/surface_color.glsl}
  lit: {type: shader.fragment, file: surface_phong.glsl, inputs: {color: ivory.color}}
  bone_layer: {type: shader.surface, mesh: bone, color: lit.shaded, opacity: 0.7}
  view: {type: compositor.raycast, volume: pelvis.intensity, color: shade.shaded, step: 0.5, surfaces: [bone_layer]}
output:
  size: [320, 240]
  view: view
  camera: {azimuth: -30, elevation: 25}
YAML
cp shaders/fragments/surface_phong.glsl "$work/surface_phong.glsl"
sed 's|float lit = ambient|float lit = ambiant|' shaders/fragments/surface_phong.glsl >"$work/phong_broken.glsl"
sed 's|shaded = vec4(color.rgb \* lit + vec3(shine), color.a);|shaded = vec4(0.1, 0.8, 0.2, color.a);|' \
    shaders/fragments/surface_phong.glsl >"$work/phong_green.glsl"
cmp -s shaders/fragments/surface_phong.glsl "$work/phong_green.glsl" && { echo "the green variant did not change the fragment"; exit 1; }

cat >"$work/script.yaml" <<'YAML'
- idle: true
- expect: {error: false}
- screenshot: a.png
- write: {file: surface_phong.glsl, from: phong_broken.glsl}
- idle: true
- expect: {error: true, contains: "surface_phong.glsl:"}
- screenshot: a_broken.png
- write: {file: surface_phong.glsl, from: phong_green.glsl}
- idle: true
- expect: {error: false}
- screenshot: b.png
- quit: true
YAML

cd "$work"
"$mgr" view scene.yaml --size 320x240 --no-cache --frames 3 --screenshot shot.png
"$mgr" render scene.yaml --size 320x240 --no-cache -o render.png
"$mgr" compare shot.png render.png | awk '{ exit !($2 >= 0.99) }' || { echo "FAIL: viewer and render differ"; exit 1; }
"$mgr" view scene.yaml --size 320x240 --no-cache --script script.yaml 2>stderr.txt || {
    cat stderr.txt
    echo "the scripted session failed"
    exit 1
}
same() { "$mgr" compare "$1" "$2" | awk '{ exit !($2 >= 0.9999) }'; }
differ() { "$mgr" compare "$1" "$2" | awk '{ exit !($2 < 0.995) }'; }
fail() { echo "FAIL: $*"; "$mgr" compare "$2" "$3"; exit 1; }
same a.png a_broken.png || fail "a broken surface GLSL edit changed the picture" a.png a_broken.png
differ a.png b.png || fail "the green surface GLSL did not change the picture" a.png b.png
grep -q "surface_phong.glsl:[0-9]*:.*error" stderr.txt || { echo "FAIL: no GLSL error with file and line on stderr"; cat stderr.txt; exit 1; }
echo "viewer session with surfaces: all checks passed"
