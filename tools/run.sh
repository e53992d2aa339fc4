#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: install, build, fetch the sample data, validate
# every scene, render the default scene (the CT head) to out/ct_head.png, then the gallery of
# vignettes (docs/gallery.md) to out/gallery/: a picture each and the guided tour's video.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
bash tools/install-deps.sh
bash tools/build.sh
bash tools/fetch-data.sh
./build/mgr validate scenes/*.yaml
mkdir -p out
./build/mgr render scenes/ct_head.yaml -o out/ct_head.png
bash tools/gallery.sh out/gallery
