#!/usr/bin/env bash
# Re-renders the golden images of tests/golden/ from scenes/*.yaml at the test size: NAME.png at
# the scene's time, each NAME-tT.png there is at time T (make the first one with
# `mgr render scenes/NAME.yaml --time T -o tests/golden/NAME-tT.png --size 128x128 --no-cache`),
# and each NAME-vVIEW.png the scene's view VIEW (`--view VIEW`).
# Run it only after looking at the new pictures and deciding they are right; commit them with
# the change.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
for scene in scenes/*.yaml; do
  name=$(basename "$scene" .yaml)
  ./build/mgr render "$scene" -o "tests/golden/$name.png" --size 128x128 --no-cache
  for timed in tests/golden/"$name"-t*.png; do
    [ -e "$timed" ] || continue
    t=${timed##*-t}
    ./build/mgr render "$scene" -o "$timed" --size 128x128 --time "${t%.png}" --no-cache
  done
  for viewed in tests/golden/"$name"-v*.png; do
    [ -e "$viewed" ] || continue
    v=${viewed##*/"$name"-v}
    ./build/mgr render "$scene" -o "$viewed" --size 128x128 --view "${v%.png}" --no-cache
  done
done
