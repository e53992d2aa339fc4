#!/usr/bin/env bash
# `mgr view VOLUME` (GLFW on Xvfb, Mesa): a volume file opens in a default four-up scene (a ray
# cast in its window and three slices), not the error a scene command gives.
set -euo pipefail
if [ -z "${DISPLAY:-}" ]; then exec "$(dirname "$0")/../support/with_xvfb.sh" bash "$0" "$@"; fi
mgr=$(realpath "${1:?usage: viewer_volume_test.sh PATH/TO/mgr}")
work=$(mktemp -d)
trap '[ -n "${KEEP:-}" ] || rm -rf "$work"' EXIT
cd "$work"
printf 'mgr: 1\nnodes:\n  pelvis: {type: image.phantom, kind: pelvis}\n' > phantom.yaml
"$mgr" export phantom.yaml --node pelvis.intensity -o pelvis.nrrd --no-cache
"$mgr" view pelvis.nrrd --size 320x240 --frames 3 --screenshot shown.png 2>stderr.txt || { cat stderr.txt; echo "FAIL: mgr view on a volume"; exit 1; }
grep -q "is a volume; showing it in a default scene" stderr.txt || { cat stderr.txt; echo "FAIL: no word of the default scene"; exit 1; }
# Not blank: the four tiles differ from a black picture.
python3 - shown.png <<'PY' || { echo "FAIL: the default scene's picture is blank"; exit 1; }
import subprocess, sys
out = subprocess.run(["oiiotool", "--stats", sys.argv[1]], capture_output=True, text=True).stdout
line = next(l for l in out.splitlines() if "Stats Avg" in l)
assert max(float(v) for v in line.split(":")[1].split()[:3]) > 0.05, line
PY
! "$mgr" render pelvis.nrrd -o never.png 2>/dev/null || { echo "FAIL: render accepted a volume as a scene"; exit 1; }
[ ! -e never.png ] || { echo "FAIL: a picture was written"; exit 1; }
echo "viewer on a volume: all checks passed"
