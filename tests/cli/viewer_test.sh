#!/usr/bin/env bash
# The viewer in a real window (GLFW on Xvfb, Mesa): a scripted session edits the scene's YAML
# and a fragment's GLSL on disk, breaks both and fixes both, without a restart. Asserts that
# each good edit changes the picture, that a broken edit keeps the last good picture and
# reports file and line, and that the fix recovers.
set -euo pipefail
# One private X server (Xvfb) for the whole session.
if [ -z "${DISPLAY:-}" ]; then exec "$(dirname "$0")/../support/with_xvfb.sh" bash "$0" "$@"; fi
mgr=$(realpath "${1:?usage: viewer_test.sh PATH/TO/mgr}")
root=$(pwd)
work=$(mktemp -d)
trap '[ -n "${KEEP:-}" ] || rm -rf "$work"' EXIT

# The pelvis phantom scene, its shade fragment a local copy that the session edits.
sed -e "s|\.\./shaders/|$root/shaders/|" -e "s|$root/shaders/fragments/phong.glsl|phong.glsl|" \
    scenes/phantom_pelvis.yaml >"$work/scene.yaml"
cp shaders/fragments/phong.glsl "$work/phong.glsl"
cp "$work/scene.yaml" "$work/good.yaml"
cp shaders/fragments/phong.glsl "$work/phong_good.glsl"
# Variants: a YAML syntax error; bone turned green; GLSL that does not compile; flat shading.
sed 's|- \[1200, 1.00, 1.00, 0.95, 0.80\]|- [1200, 1.00, 1.00, 0.95, 0.80|' "$work/good.yaml" >"$work/broken.yaml"
sed 's|- \[200, 0.95, 0.90, 0.80, 0.20\]|- [200, 0.10, 0.90, 0.20, 0.20]|; s|- \[1200, 1.00, 1.00, 0.95, 0.80\]|- [1200, 0.10, 1.00, 0.10, 0.80]|' \
    "$work/good.yaml" >"$work/green.yaml"
sed 's|float lit = ambient|float lit = ambiant|' "$work/phong_good.glsl" >"$work/phong_broken.glsl"
sed 's|float lit = ambient + diffuse \* max(dot(n, l), 0.0);|float lit = 0.4;|' "$work/phong_good.glsl" >"$work/phong_flat.glsl"
cmp -s "$work/good.yaml" "$work/green.yaml" && { echo "the green variant did not change the scene"; exit 1; }
cmp -s "$work/phong_good.glsl" "$work/phong_flat.glsl" && { echo "the flat variant did not change the fragment"; exit 1; }

cat >"$work/script.yaml" <<'YAML'
- idle: true
- expect: {error: false}
- screenshot: a.png
- replace: {file: scene.yaml, from: broken.yaml}    # as editors that rename a new file over the old
- idle: true
- expect: {error: true, contains: "scene.yaml:"}
- screenshot: a_broken.png
- replace: {file: scene.yaml, from: green.yaml}
- idle: true
- expect: {error: false}
- screenshot: b.png
- write: {file: phong.glsl, from: phong_broken.glsl}  # in place
- idle: true
- expect: {error: true, contains: "phong.glsl:"}
- screenshot: b_broken.png
- write: {file: phong.glsl, from: phong_flat.glsl}
- idle: true
- expect: {error: false}
- screenshot: c.png
- set: {classify.params.opacity: 4.0}
- idle: true
- screenshot: d.png
- save: saved.yaml
- drag: {frames: 5, azimuth: 20}
- idle: true
- quit: true
YAML

cd "$work"
# --frames N --screenshot: the window's picture is the one `mgr render` makes.
"$mgr" view scene.yaml --size 320x240 --no-cache --frames 3 --screenshot shot.png
"$mgr" render scene.yaml --size 320x240 --no-cache -o render.png
"$mgr" compare shot.png render.png | awk '{ exit !($2 >= 0.99) }' || { echo "FAIL: viewer and render differ"; exit 1; }
# A scene that cannot load: exit 2, its error, no screenshot.
set +e
"$mgr" view broken.yaml --frames 3 --screenshot none.png 2>err.txt
code=$?
set -e
[ "$code" = 2 ] || { echo "FAIL: a broken scene gave exit code $code, not 2"; exit 1; }
# The unclosed row is reported on the line after it.
line=$(( $(grep -n -F -- '- [1200, 1.00, 1.00, 0.95, 0.80' broken.yaml | cut -d: -f1) + 1 ))
grep -q "broken.yaml:$line:" err.txt || { echo "FAIL: the error does not name line $line"; cat err.txt; exit 1; }
[ ! -e none.png ] || { echo "FAIL: a screenshot was written for a broken scene"; exit 1; }

"$mgr" view scene.yaml --size 320x240 --no-cache --script script.yaml 2>stderr.txt || {
    cat stderr.txt
    echo "the scripted session failed"
    exit 1
}
cat stderr.txt

same() { "$mgr" compare "$1" "$2" | awk '{ exit !($2 >= 0.9999) }'; }
differ() { "$mgr" compare "$1" "$2" | awk '{ exit !($2 < 0.995) }'; }
fail() { echo "FAIL: $*"; "$mgr" compare "$2" "$3"; exit 1; }
same a.png a_broken.png || fail "a broken YAML edit changed the picture" a.png a_broken.png
differ a.png b.png || fail "the green transfer function did not change the picture" a.png b.png
same b.png b_broken.png || fail "a broken GLSL edit changed the picture" b.png b_broken.png
differ b.png c.png || fail "the flat-shading GLSL did not change the picture" b.png c.png
differ c.png d.png || fail "the panel edit (classify.params.opacity) did not change the picture" c.png d.png
grep -q "scene.yaml:[0-9]*:[0-9]*: error" stderr.txt || { echo "FAIL: no YAML error with file and line on stderr"; exit 1; }
grep -q "phong.glsl:[0-9]*:.*error" stderr.txt || { echo "FAIL: no GLSL error with file and line on stderr"; exit 1; }
grep -q "edit to first frame" stderr.txt || { echo "FAIL: no reload timing"; exit 1; }
grep -q "opacity: 4" saved.yaml || { echo "FAIL: the saved scene lacks the edit"; cat saved.yaml; exit 1; }
"$mgr" validate saved.yaml
echo "viewer session: all checks passed"
