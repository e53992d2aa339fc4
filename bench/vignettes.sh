#!/usr/bin/env bash
# The vignettes' benchmark (docs/gallery.md): each vignette's frame rate over the plain ray
# caster's on the same data, size and machine, one after the other in this one run.
#   bench/vignettes.sh [FRAMES] [SIZE]    (default 8 frames, 256x256; needs tools/fetch-data.sh)
# Each row: a vignette view, its plain baseline, both timed by `mgr bench` (an orbit, or frames
# along the camera path where one is given), and vignette fps / plain fps (the issue's goal:
# >= 0.75; the seed reports 0.33-0.6).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
mgr=${MGR:-$root/build/mgr}
frames=${1:-8}
size=${2:-256x256}
cd "$root"
fps() { "$mgr" bench "$@" --frames "$frames" --size "$size" --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["fps"])'; }
row() {  # NAME "VIGNETTE ARGS" "PLAIN ARGS"
  local v p
  v=$(eval fps "$2")
  p=$(eval fps "$3")
  printf '%-22s %8.2f %8.2f %7.2f\n' "$1" "$v" "$p" "$(python3 -c "print($v / $p)")"
}
printf '%-22s %8s %8s %7s\n' vignette fps "plain" ratio
row head_atlas "scenes/head_atlas.yaml" "scenes/head_atlas.yaml --view plain"
row head_coronal "scenes/head_atlas.yaml --view coronal" "scenes/head_atlas.yaml --view coronal --set coronal.color=plain_shade.shaded"
row brain_atlas "scenes/brain_atlas.yaml" "scenes/brain_atlas.yaml --view plain"
row v1_cross_modal "scenes/pelvis_mr.yaml --view view" "scenes/phantom_pelvis.yaml"
row v1_without_the_swap "scenes/pelvis_mr.yaml --view view" "scenes/pelvis_mr.yaml --view view --set open.inputs.color=classify.color"
row v2_planning "scenes/pelvis_planning.yaml --view view" "scenes/phantom_pelvis.yaml"
row v2_regions "scenes/pelvis_planning.yaml --view regions" "scenes/phantom_pelvis.yaml"
row v2_importance "scenes/pelvis_importance.yaml" "scenes/phantom_pelvis.yaml"
row v2_importance_alone "scenes/pelvis_importance.yaml" "scenes/pelvis_importance.yaml --view plain"
row v3_setup "scenes/setup_validation.yaml --view skin" "scenes/phantom_pelvis.yaml"
row v3_face_photo "scenes/ct_head_photo.yaml" "scenes/ct_head.yaml"
row v3_the_photo_alone "scenes/ct_head_photo.yaml" "scenes/ct_head_photo.yaml --set shade_photo.inputs.color=classify.color"
row v4_tour_labelled "scenes/guided_tour.yaml --view labelled --path tour" "scenes/guided_tour.yaml --view virtual --path tour"
row v4_tour_hidden "scenes/guided_tour.yaml --view hidden --path tour" "scenes/guided_tour.yaml --view virtual --path tour"
row v5_open_endoscopy "scenes/open_endoscopy.yaml" "scenes/ct_head.yaml"
row v5_the_method_alone "scenes/open_endoscopy.yaml" "scenes/open_endoscopy.yaml --set 'view.surfaces=[]'"
