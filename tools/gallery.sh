#!/usr/bin/env bash
# The gallery (docs/gallery.md): every vignette rendered by mgr to a picture, and the guided
# tour's camera path to a video.
#   tools/gallery.sh [OUT] [SIZE]   (default out/gallery, each scene's own output.size)
# With SIZE (e.g. 256x256) every picture is that size; the video is always 480x160.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
mgr=${MGR:-$root/build/mgr}
out=${1:-$root/out/gallery}
size=${2:-}
cd "$root"
mkdir -p "$out"
sized() { if [ -n "$size" ]; then echo "--size $size"; fi; }
render() {  # NAME SCENE [ARGS...]
  local name=$1 scene=$2
  shift 2
  # shellcheck disable=SC2046
  "$mgr" render "$scene" -o "$out/$name.png" $(sized) "$@"
}
render head_atlas scenes/head_atlas.yaml
render brain_atlas scenes/brain_atlas.yaml
render brain_transfer scenes/brain_atlas.yaml --view transfer
render v1_cross_modal scenes/pelvis_mr.yaml
render v2_planning scenes/pelvis_planning.yaml --time 1
render v2_importance scenes/pelvis_importance.yaml --time 1
render v3_setup scenes/ct_head_photo.yaml
render v4_guided_tour scenes/guided_tour.yaml
render v4_from_outside scenes/guided_tour.yaml --camera outside
render v5_open_endoscopy scenes/open_endoscopy.yaml
if command -v ffmpeg >/dev/null 2>&1; then
  "$mgr" render scenes/guided_tour.yaml --path tour --size 480x160 --fps 12 -o "$out/v4_guided_tour.mp4"
else
  echo "gallery: no ffmpeg, so no video (tools/install-deps.sh installs it)" >&2
fi
echo "gallery: pictures and the tour's video are in $out"
