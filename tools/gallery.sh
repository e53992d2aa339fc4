#!/usr/bin/env bash
# The gallery (docs/gallery.md): every vignette rendered by mgr to a picture, and the guided
# tour's camera path to a video.
#   tools/gallery.sh [OUT] [WIDTH]   (default out/gallery, 768 pixels wide)
# Every picture is WIDTH pixels wide at its view's aspect (docs/gallery/ holds the gallery at
# WIDTH 256 for the page); the video is 480 x 160 either way.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
mgr=${MGR:-$root/build/mgr}
out=${1:-$root/out/gallery}
width=${2:-768}
cd "$root"
mkdir -p "$out"
render() {  # NAME SCENE ASPECT [ARGS...]; ASPECT is the scene's width over height: 1, 2 or 3
  local name=$1 scene=$2 aspect=$3
  shift 3
  "$mgr" render "$scene" -o "$out/$name.png" --size "${width}x$((width / aspect))" "$@"
}
render head_atlas scenes/head_atlas.yaml 1
render head_coronal scenes/head_atlas.yaml 1 --view coronal --camera front
render brain_atlas scenes/brain_atlas.yaml 1
render brain_transfer scenes/brain_atlas.yaml 2 --view transfer
render brain_window scenes/brain_catalog.yaml 1 --view window
render brain_linked scenes/brain_atlas.yaml 1 --view atlas --camera atlas
render v1_cross_modal scenes/pelvis_mr.yaml 2
render v2_planning scenes/pelvis_planning.yaml 2 --time 1
render v2_under_error scenes/pelvis_planning.yaml 1 --view under_error --camera close --time 1 --set "pelvis.transform.translate=[12,0,0]"
render v2_regions scenes/pelvis_planning.yaml 1 --view regions --camera close --time 1 --set "pelvis.transform.translate=[12,0,0]"
render v2_importance scenes/pelvis_importance.yaml 1 --time 1
render v3_setup scenes/setup_validation.yaml 2
render v3_face scenes/ct_head_photo.yaml 1
render v4_guided_tour scenes/guided_tour.yaml 3
render v4_from_outside scenes/guided_tour.yaml 3 --camera outside
render v5_open_endoscopy scenes/open_endoscopy.yaml 1
if command -v ffmpeg >/dev/null 2>&1; then
  "$mgr" render scenes/guided_tour.yaml --path tour --size 480x160 --fps 12 -o "$out/v4_guided_tour.mp4"
else
  echo "gallery: no ffmpeg, so no video (tools/install-deps.sh installs it)" >&2
fi
echo "gallery: the vignettes' pictures and the guided tour's video are in $out"
