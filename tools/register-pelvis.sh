#!/usr/bin/env bash
# A real registration through the deformation pipeline (docs/deformation.md): the analytic
# pelvis with its bladder a quarter full (moving) registered to the full one (fixed) by
# elastix (B-spline, tools/elastix/bspline.txt), the field written by transformix (-def all),
# then the empty CT pulled along it (tools/elastix/pelvis_registered.yaml) and rendered at
# t = 0 and t = 1, each compared (SSIM, mgr compare) with the render of the full phantom.
# Also the phantom's own analytic field at t = 1, and a video of the sweep.
#
# usage: tools/register-pelvis.sh OUT [MGR] [--check]
#   OUT      folder for the images, the field and the video
#   MGR      the mgr binary (default build/mgr)
#   --check  exit 1 unless the registered t = 1 frame is closer to the target than t = 0
#            (the test; it leaves out the video)
set -euo pipefail
out=${1:?usage: register-pelvis.sh OUT [MGR] [--check]}
mgr=${2:-build/mgr}
check=${3:-}
here=$(cd "$(dirname "$0")" && pwd)
for tool in elastix transformix; do
  command -v "$tool" >/dev/null || { echo "register-pelvis: $tool is missing (apt-get install elastix)" >&2; exit 1; }
done
mkdir -p "$out/elastix"
scene="$here/elastix/pelvis_registered.yaml"

"$mgr" export "$here/elastix/pelvis_pair.yaml" --node empty.intensity -o "$out/moving.nrrd" --no-cache
"$mgr" export "$here/elastix/pelvis_pair.yaml" --node full.intensity -o "$out/fixed.nrrd" --no-cache
SECONDS=0
elastix -f "$out/fixed.nrrd" -m "$out/moving.nrrd" -p "$here/elastix/bspline.txt" -out "$out/elastix" \
  -threads "$(nproc)" > "$out/elastix/stdout.txt"
transformix -def all -tp "$out/elastix/TransformParameters.0.txt" -out "$out/elastix" > "$out/elastix/transformix-stdout.txt"
field="$out/elastix/deformationField.nrrd"
echo "register-pelvis: elastix and transformix took ${SECONDS} s"

render() { "$mgr" render "$scene" --no-cache --set "registered.file=$field" "$@" > /dev/null; }
render --time 0 -o "$out/t0.png"
render --time 1 -o "$out/t1.png"
render --time 1 --view analytic -o "$out/analytic-t1.png"
render --time 0 --set pelvis.pelvis.bladder_fill=1.0 -o "$out/target.png"
[ "$check" = "--check" ] || render --time 0:1:0.05 --fps 10 -o "$out/sweep.mp4"

ssim() { "$mgr" compare "$1" "$out/target.png" | awk '{print $2}'; }
before=$(ssim "$out/t0.png")
after=$(ssim "$out/t1.png")
analytic=$(ssim "$out/analytic-t1.png")
echo "register-pelvis: SSIM against the full phantom: t = 0 $before, registered t = 1 $after, analytic field t = 1 $analytic"
if [ "$check" = "--check" ]; then
  awk -v a="$after" -v b="$before" 'BEGIN { exit !(a > b + 0.005) }' ||
    { echo "register-pelvis: the registered frame ($after) is not closer to the target than t = 0 ($before)" >&2; exit 1; }
fi
