#!/usr/bin/env bash
# The viewer soak (docs/hardening.md): scripted reloads for SECONDS (default 600) under Xvfb on
# the pelvis phantom: good edits, broken and fixed YAML, GLSL that does not compile and its fix,
# a node renamed and renamed back, a node added and deleted, a parameter set from the panels.
# After each round the viewer prints its resident memory and the GL objects, uploads and
# programs it holds; this prints the first and last rounds and the growth after warm-up (the
# first fifth of the rounds). Numbers, not verdicts; the target is growth under 5 %.
#   bench/viewer_soak.sh [SECONDS] [PATH/TO/mgr]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-600}
mgr=$(realpath "${2:-$root/build/mgr}")
if [ -z "${DISPLAY:-}" ]; then exec "$root/tests/support/with_xvfb.sh" bash "$0" "$seconds" "$mgr"; fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

sed -e "s|\.\./shaders/|$root/shaders/|" -e "s|$root/shaders/fragments/phong.glsl|phong.glsl|" \
    -e "s|size: \[512, 512\]|size: [256, 256]|" "$root/scenes/phantom_pelvis.yaml" >"$work/good.yaml"
cp "$root/shaders/fragments/phong.glsl" "$work/phong_good.glsl"
sed 's|- \[1200, 1.00, 1.00, 0.95, 0.80\]|- [1200, 1.00, 1.00, 0.95, 0.80|' "$work/good.yaml" >"$work/broken.yaml"
sed 's|- \[200, 0.95, 0.90, 0.80, 0.20\]|- [200, 0.10, 0.90, 0.20, 0.20]|' "$work/good.yaml" >"$work/green.yaml"
sed 's|\bshade\b|lit|g' "$work/good.yaml" >"$work/renamed.yaml"
sed 's|^  view: |  extra: {type: shader.fragment, file: '"$root"'/shaders/fragments/sample.glsl, inputs: {volume: pelvis.dose}}\n  view: |' \
    "$work/good.yaml" >"$work/added.yaml"
sed 's|float lit = ambient|float lit = ambiant|' "$work/phong_good.glsl" >"$work/phong_broken.glsl"
sed 's|float lit = ambient + diffuse \* max(dot(n, l), 0.0);|float lit = 0.4;|' "$work/phong_good.glsl" >"$work/phong_flat.glsl"
for variant in broken green renamed added; do
    cmp -s "$work/good.yaml" "$work/$variant.yaml" && { echo "viewer_soak: the $variant variant did not change the scene"; exit 1; }
done
cp "$work/good.yaml" "$work/scene.yaml"
cp "$work/phong_good.glsl" "$work/phong.glsl"

{
    echo "- idle: true"
    echo "- stats: 0"
    for round in $(seq 1 1500); do
        cat <<YAML
- replace: {file: scene.yaml, from: broken.yaml}
- idle: true
- replace: {file: scene.yaml, from: green.yaml}
- idle: true
- write: {file: phong.glsl, from: phong_broken.glsl}
- idle: true
- write: {file: phong.glsl, from: phong_flat.glsl}
- idle: true
- replace: {file: scene.yaml, from: renamed.yaml}
- idle: true
- replace: {file: scene.yaml, from: added.yaml}
- idle: true
- set: {classify.params.opacity: $((round % 4 + 1))}
- idle: true
- write: {file: phong.glsl, from: phong_good.glsl}
- replace: {file: scene.yaml, from: good.yaml}
- idle: true
- stats: $round
YAML
    done
} >"$work/script.yaml"

cd "$work"
set +e
timeout -s KILL "$seconds" "$mgr" view scene.yaml --size 320x240 --no-cache --script script.yaml >"$work/out.txt" 2>"$work/err.txt"
set -e
grep '^stats ' "$work/out.txt" >"$work/stats.txt" || { echo "viewer_soak: no stats; stderr:"; tail -5 "$work/err.txt"; exit 1; }
python3 - "$work/stats.txt" "$seconds" <<'PY'
import sys
rows = []
for line in open(sys.argv[1]):
    parts = line.split()
    rows.append({"round": int(parts[1]), **{k: int(v) for k, v in (p.split("=") for p in parts[2:])}})
if len(rows) < 6:
    sys.exit(f"viewer_soak: only {len(rows)} rounds in {sys.argv[2]} s")
warm = rows[max(1, len(rows) // 5)]
last = rows[-1]
print(f"viewer_soak: {len(rows) - 1} rounds of 8 reloads in {sys.argv[2]} s")
for key in ("rss_kib", "gl_objects", "uploads", "programs"):
    peak = max(r[key] for r in rows[rows.index(warm):])
    growth = 100.0 * (peak - warm[key]) / warm[key] if warm[key] else 0.0
    print(f"  {key:10s} first {rows[0][key]:8d}  after warm-up (round {warm['round']}) {warm[key]:8d}  "
          f"last {last[key]:8d}  peak after warm-up {peak:8d}  growth {growth:+.1f} %")
PY
