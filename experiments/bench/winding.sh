#!/usr/bin/env bash
# Winding-number state time on open meshes (results/bench/winding.csv, RESULTS_winding.md):
# bench_winding on the scan-like holed spheres (experiments/bench/holed_sphere.h: n = 54 and 108,
# about 50k and 200k triangles after the holes) and bunny.ply at 128^3, in alternating rounds
# under nice -n 19, with the 1-minute load average of each run. Methods: blocks (vox.distance's
# default: the voxels near a cap decided block by block) and walk (the per-row walk before it);
# state_hash equal across methods means identical signs.
# Usage: bash experiments/bench/winding.sh [ROUNDS]   (from the repository root, after a build)
set -euo pipefail
cd "$(dirname "$0")/../.."
ROUNDS=${1:-3}
OUT=${VOXLAB_BENCH_OUT:-results/bench/winding.csv}
echo "round,mesh,triangles,boundary_edges,cap_triangles,method,n,state_ms,exact_winding_voxels,block_evaluations,block_voxels,state_hash,load" > "$OUT"
for r in $(seq 1 "$ROUNDS"); do
  for mesh in sphere50k sphere200k bunny; do
    for method in blocks walk; do
      line=$(nice -n 19 build/bin/bench_winding "$mesh" 128 "$method")
      val() { echo "$line" | sed -n "s/.* $1=\([^ ]*\).*/\1/p"; }
      echo "$r,$mesh,$(val triangles),$(val boundary_edges),$(val cap_triangles),$method,128,$(val state_ms),$(val exact_winding_voxels),$(val block_evaluations),$(val block_voxels),$(val state_hash),$(cut -d' ' -f1 /proc/loadavg)" >> "$OUT"
    done
  done
done
cat "$OUT"
