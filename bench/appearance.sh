#!/usr/bin/env bash
# The appearance benchmark (docs/appearance.md): every view of bench/appearance.yaml, one
# after another in this one session, each frame time and its ratio to the plain ray caster's.
#   bench/appearance.sh [FRAMES] [SIZE]        (default 10 frames, 512x512; needs tools/fetch-data.sh)
#   VIEWS="transfer swap" bench/appearance.sh  (only those views, between the two plain runs)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
mgr=${MGR:-$root/build/mgr}
frames=${1:-10}
size=${2:-512x512}
scene=$root/bench/appearance.yaml
ms() { "$mgr" bench "$scene" --view "$1" --frames "$frames" --size "$size" --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["ms_per_frame"])'; }
plain=$(ms plain)
printf '%-12s %9s %7s\n' view ms/frame "of plain"
printf '%-12s %9.0f %7.2f\n' plain "$plain" 1
for view in ${VIEWS:-rules_world rules_model rules_all bump_caps bump_all model_bump transfer swap}; do
  t=$(ms "$view")
  printf '%-12s %9.0f %7.2f\n' "$view" "$t" "$(python3 -c "print($plain / $t)")"
done
printf '%-12s %9.0f %7.2f   (again: the machine drifted this much)\n' plain "$(ms plain)" 1
