#!/usr/bin/env bash
# MGR's ray caster against the peer a user would pick instead, VTK 9.1's
# vtkGPUVolumeRayCastMapper, in one run on the same machine: the Cranium CT, the same
# transfer function (read from scenes/ct_head.yaml), 0.5 mm steps, shading on, 512 x 512,
# a 60-frame orbit, headless Mesa. Prints both frame rates and their ratio, and the quality
# of each as SSIM against its own 0.1 mm-step rendering. Then the slice compositor at 100
# and 200 planes (the seed's Table 4 settings). Run as root the first time (packages).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
frames=${FRAMES:-60}
out=${OUT:-out/bench}
mkdir -p "$out"
bash bench/install-bench-deps.sh >/dev/null
bash tools/build.sh >/dev/null
bash tools/fetch-data.sh >/dev/null
xvfb() { xvfb-run -a -s "-screen 0 1280x1024x24" "$@"; }
# Frame 0 of both orbits is azimuth 30, elevation 10: the scene's camera.
mgr_json=$(./build/mgr bench scenes/ct_head.yaml --frames "$frames" --size 512x512 --json --save "$out/mgr_0.5mm.png")
./build/mgr render scenes/ct_head.yaml --size 512x512 --set view.step=0.1 -o "$out/mgr_0.1mm.png" >/dev/null
vtk_json=$(xvfb /usr/bin/python3 bench/vtk_peer.py --tf scenes/ct_head.yaml --frames "$frames" --azimuth 30 --elevation 10 \
  --out "$out/vtk_0.5mm.png")
xvfb /usr/bin/python3 bench/vtk_peer.py --tf scenes/ct_head.yaml --frames 1 --step 0.1 --azimuth 30 --elevation 10 \
  --out "$out/vtk_0.1mm.png" >/dev/null
mgr_ssim=$(./build/mgr compare "$out/mgr_0.5mm.png" "$out/mgr_0.1mm.png" | awk '{print $2}')
vtk_ssim=$(./build/mgr compare "$out/vtk_0.5mm.png" "$out/vtk_0.1mm.png" | awk '{print $2}')
echo "mgr: $mgr_json"
echo "vtk: $vtk_json"
/usr/bin/python3 - "$mgr_json" "$vtk_json" "$mgr_ssim" "$vtk_ssim" <<'PY'
import json, sys
m, v = json.loads(sys.argv[1]), json.loads(sys.argv[2])
print(f"MGR {m['fps']:.2f} fps ({m['ms_per_frame']:.0f} ms/frame), SSIM vs 0.1 mm {float(sys.argv[3]):.4f}")
print(f"VTK {v['fps']:.2f} fps ({v['ms_per_frame']:.0f} ms/frame), SSIM vs 0.1 mm {float(sys.argv[4]):.4f}")
print(f"ratio MGR / VTK: {m['fps'] / v['fps']:.2f}x  (target >= 3x at SSIM >= 0.97)")
PY
for planes in 100 200; do
  ./build/mgr bench scenes/ct_head.yaml --view slices --set slices.planes=$planes --frames "$frames" --size 512x512 --json |
    /usr/bin/python3 -c "import json,sys; d=json.load(sys.stdin); print(f'slices, $planes planes: {d[\"ms_per_frame\"]:.1f} ms/frame ({d[\"fps\"]:.2f} fps)')"
done

# Surfaces with the volume (docs/surfaces.md): the skull segmented from the CT (shape.mesh
# labels:, 334 k vertices) drawn by MGR's shader.surface and by vtkPolyDataMapper with the same
# ray-cast volume, opaque and at opacity 0.4 (depth-peeled four deep by both). The mesh goes to
# VTK as MGR exports it, so both draw the same triangles.
mgr_surfaces() {
  ./build/mgr "$1" bench/ct_head_surfaces.yaml --set "surfaces.surfaces=[skull_layer]" --set skull_layer.opacity="$2" "${@:3}"
}
./build/mgr export bench/ct_head_surfaces.yaml --node skull_mesh -o "$out/skull.ply" >/dev/null
for opacity in 1 0.4; do
  m=$(mgr_surfaces bench "$opacity" --frames "$frames" --size 512x512 --json --save "$out/mgr_skull_$opacity.png")
  v=$(xvfb /usr/bin/python3 bench/vtk_peer.py --tf scenes/ct_head.yaml --frames "$frames" --azimuth 30 --elevation 10 \
    --mesh "$out/skull.ply" --mesh-opacity "$opacity" --peels 4 --out "$out/vtk_skull_$opacity.png")
  ssim=$(./build/mgr compare "$out/mgr_skull_$opacity.png" "$out/vtk_skull_$opacity.png" | awk '{print $2}')
  /usr/bin/python3 - "$m" "$v" "$ssim" "$opacity" <<'PY'
import json, sys
m, v = json.loads(sys.argv[1]), json.loads(sys.argv[2])
kind = "opaque" if float(sys.argv[4]) >= 1 else f"translucent {sys.argv[4]}"
print(f"skull {kind}: MGR {m['ms_per_frame']:.0f} ms/frame, VTK {v['ms_per_frame']:.0f} ms/frame, "
      f"MGR / VTK fps {m['fps'] / v['fps']:.2f}x, SSIM MGR vs VTK {float(sys.argv[3]):.4f}")
PY
done
