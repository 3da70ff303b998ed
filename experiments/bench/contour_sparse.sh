#!/usr/bin/env bash
# Contour reconstruction at 0.25 mm cells, dense against sparse storage
# (results/bench/contour_sparse.csv, RESULTS_contour_sparse.md): bench_contour_sparse on the
# 100-slice body-sized outline, methods alternating within each round, each run its own process
# (its peak RSS is its own), with the 1-minute load average; z_subdivisions 1 (the slice planes,
# as the thesis) for both, and 10 (0.25 mm in z too: 1011 planes, 4.6 GB as a dense volume) for
# the sparse grid only.
# Usage: bash experiments/bench/contour_sparse.sh [ROUNDS]   (from the repository root, after a build)
set -euo pipefail
cd "$(dirname "$0")/../.."
ROUNDS=${1:-3}
OUT=${VOXLAB_BENCH_OUT:-results/bench/contour_sparse.csv}
echo "round,method,cell,z_subdivisions,planes,grid_points,ms,active_voxels,grid_bytes,dense_bytes,peak_rss_mb,load" > "$OUT"
for r in $(seq 1 "$ROUNDS"); do
  for m in sparse dense; do
    echo "$r,$(build/bin/bench_contour_sparse "$m" 0.25 1),$(cut -d' ' -f1 /proc/loadavg)" >> "$OUT"
  done
  echo "$r,$(build/bin/bench_contour_sparse sparse 0.25 10),$(cut -d' ' -f1 /proc/loadavg)" >> "$OUT"
done
cat "$OUT"
