#!/usr/bin/env bash
# Mesh to narrow-band level set against OpenVDB (results/bench/sparse_voxelise.csv,
# RESULTS_sparse_voxelise.md): bench_sparse_voxelise for voxlab (vox.distance storage: sparse) and
# openvdb (tools::meshToLevelSet, half width 3) on bunny.ply (69,451 triangles) and bunny.ply
# subdivided once (277,804), 1 and 2 threads, methods alternating within each round, each run its
# own process (its peak RSS is its own), with the 1-minute load average of each run.
# Usage: bash experiments/bench/sparse_voxelise.sh [ROUNDS] [CASES] [ROUNDS_2048]
#   CASES: N:SUBDIVISIONS, default "512:0 512:1 1024:1 2048:1"   (from the repository root, after a build)
set -euo pipefail
cd "$(dirname "$0")/../.."
ROUNDS=${1:-3}
CASES=${2:-"512:0 512:1 1024:1 2048:1"}
ROUNDS_2048=${3:-2}
OUT=${VOXLAB_BENCH_OUT:-results/bench/sparse_voxelise.csv}
echo "round,method,n,threads,triangles,ms,active_voxels,leaves,tree_bytes,peak_rss_mb,inside_voxels,load" > "$OUT"
for c in $CASES; do
  n=${c%%:*}
  sub=${c##*:}
  rounds=$ROUNDS
  [ "$n" -ge 2048 ] && rounds=$ROUNDS_2048
  for r in $(seq 1 "$rounds"); do
    for t in 1 2; do
      for m in voxlab openvdb; do
        line=$(build/bin/bench_sparse_voxelise "$m" "$n" "$t" "$sub" 2>/dev/null)
        echo "$r,$line,$(cut -d' ' -f1 /proc/loadavg)" >> "$OUT"
      done
    done
  done
done
cat "$OUT"
