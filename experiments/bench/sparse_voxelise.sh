#!/usr/bin/env bash
# Mesh to narrow-band level set against OpenVDB (results/bench/sparse_voxelise.csv,
# RESULTS_sparse_voxelise.md): bench_sparse_voxelise for voxlab (vox.distance storage: sparse) and
# openvdb (tools::meshToLevelSet, half width 3) on bunny.ply subdivided once (277,804 triangles),
# at 512^3, 1024^3 and 2048^3, 1 and 2 threads, methods alternating within each round, each run
# its own process (its peak RSS is its own), with the 1-minute load average of each run.
# Usage: bash experiments/bench/sparse_voxelise.sh [ROUNDS] [SIZES]   (from the repository root, after a build)
set -euo pipefail
cd "$(dirname "$0")/../.."
ROUNDS=${1:-3}
SIZES=${2:-"512 1024 2048"}
OUT=${VOXLAB_BENCH_OUT:-results/bench/sparse_voxelise.csv}
echo "round,method,n,threads,triangles,ms,active_voxels,leaves,tree_bytes,peak_rss_mb,inside_voxels,load" > "$OUT"
for n in $SIZES; do
  for r in $(seq 1 "$ROUNDS"); do
    for t in 1 2; do
      for m in voxlab openvdb; do
        line=$(build/bin/bench_sparse_voxelise "$m" "$n" "$t" 1 2>/dev/null)
        echo "$r,$line,$(cut -d' ' -f1 /proc/loadavg)" >> "$OUT"
      done
    done
  done
done
cat "$OUT"
