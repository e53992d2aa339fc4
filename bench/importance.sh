#!/usr/bin/env bash
# The importance benchmark (docs/importance.md): every view of bench/importance.yaml, one after
# another in this one session, each frame time and its ratio to the plain ray caster's. Each
# orbit sweeps the time from 0 to 1, so the bladder fills while the camera turns; then `static`
# and `dynamic` again at time 1, where they cut the same holes: dynamic over static.
#   bench/importance.sh [FRAMES] [SIZE]        (default 10 frames, 512x512; needs no data)
#   VIEWS="static dynamic" bench/importance.sh (only those views, between the two plain runs)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
mgr=${MGR:-$root/build/mgr}
frames=${1:-10}
size=${2:-512x512}
scene=$root/bench/importance.yaml
ms() { "$mgr" bench "$scene" --view "$@" --frames "$frames" --size "$size" --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["ms_per_frame"])'; }
plain=$(ms plain)
printf '%-12s %9s %7s\n' view ms/frame "of plain"
printf '%-12s %9.0f %7.2f\n' plain "$plain" 1
for view in ${VIEWS:-ranked tinted dynamic flashlight shadow}; do
  t=$(ms "$view")
  printf '%-12s %9.0f %7.2f\n' "$view" "$t" "$(python3 -c "print($plain / $t)")"
done
printf '%-12s %9.0f %7.2f   (again: the machine drifted this much)\n' plain "$(ms plain)" 1
still=$(ms static --time 1)
moving=$(ms dynamic --time 1)
printf '%-12s %9.0f\n%-12s %9.0f %7.2f   (dynamic over static, both at time 1)\n' "static t=1" "$still" "dynamic t=1" "$moving" \
  "$(python3 -c "print($moving / $still)")"
