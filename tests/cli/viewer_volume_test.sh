#!/usr/bin/env bash
# `mgr view VOLUME` (GLFW on Xvfb, Mesa): a volume file opens in a default four-up scene (a ray
# cast in its window and three slices), not the error a scene command gives.
set -euo pipefail
if [ -z "${DISPLAY:-}" ]; then exec "$(dirname "$0")/../support/with_xvfb.sh" bash "$0" "$@"; fi
mgr=$(realpath "${1:?usage: viewer_volume_test.sh PATH/TO/mgr}")
root=$(cd "$(dirname "$0")/../.." && pwd)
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
# A DICOM folder (pydicom's test series, from tools/fetch-data.sh): one of its 13 series by
# --series, in a DICOMDIR too; without --series, exit 2 with the list and nothing left behind.
dicom=$root/data/dicom/test_files/dicomdirtests
[ -d "$dicom" ] || { echo "FAIL: $dicom is missing: run tools/fetch-data.sh"; exit 1; }
for source in "$dicom" "$dicom/DICOMDIR"; do
    "$mgr" view "$source" --series 'SmartScore - Gated 0.5 sec' --size 160x120 --frames 2 --screenshot series.png 2>stderr.txt ||
        { cat stderr.txt; echo "FAIL: mgr view on $source --series"; exit 1; }
    grep -q "holds a DICOM series; showing it in a default scene" stderr.txt || { cat stderr.txt; echo "FAIL: no word of the default scene"; exit 1; }
    oiiotool --stats series.png | grep "Stats Max" | grep -qv "Stats Max: 0 0 0" || { echo "FAIL: $source shows a black picture"; exit 1; }
done
before=$(find "${TMPDIR:-/tmp}" -maxdepth 1 -name "mgr-view-*" | wc -l)
code=0; "$mgr" view "$dicom" --frames 1 2>stderr.txt || code=$?
[ "$code" -eq 2 ] || { cat stderr.txt; echo "FAIL: several series without --series: exit $code, expected 2"; exit 1; }
grep -q "13 DICOM series here; pick one with 'series:' in a scene or --series" stderr.txt || { cat stderr.txt; echo "FAIL: no list of the series"; exit 1; }
[ "$(find "${TMPDIR:-/tmp}" -maxdepth 1 -name "mgr-view-*" | wc -l)" -eq "$before" ] || { echo "FAIL: a default scene was left behind"; exit 1; }
code=0; "$mgr" view phantom.yaml --series 5 --frames 1 2>stderr.txt || code=$?
[ "$code" -eq 2 ] && grep -q "command line.*--series.*is for a DICOM folder" stderr.txt || { cat stderr.txt; echo "FAIL: --series on a scene"; exit 1; }
! "$mgr" render pelvis.nrrd -o never.png 2>/dev/null || { echo "FAIL: render accepted a volume as a scene"; exit 1; }
[ ! -e never.png ] || { echo "FAIL: a picture was written"; exit 1; }
echo "viewer on a volume: all checks passed"
