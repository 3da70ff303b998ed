#!/usr/bin/env bash
# DSR of a sparse 1024^3 narrow band against the dense render of the 256^3 one (issue 14;
# results/bench/dsr_sparse.csv, RESULTS_dsr_sparse.md): bench_dsr_sparse in alternating rounds
# (dense 256 then sparse 1024, at 1 and 2 threads, plain and blocks traversal) under nice -n 19,
# one process per line so each peak RSS is that mode's own, with the 1-minute load average of
# each run. Images of the first round go to runs/bench_dsr_sparse/ (ignored by git). Last, once:
# the dense render of the same 1024^3 grid (densify(): a 3.4 GB float box), whose image_hash must
# equal the sparse rows' and whose memory is what reading sparse saves.
# Usage: bash experiments/bench/dsr_sparse.sh [ROUNDS] [FRAMES]   (from the repository root, after a build)
set -euo pipefail
cd "$(dirname "$0")/../.."
ROUNDS=${1:-3}
FRAMES=${2:-5}
OUT=${VOXLAB_BENCH_OUT:-results/bench/dsr_sparse.csv}
IMG=runs/bench_dsr_sparse
mkdir -p "$IMG"
KEYS="tau box active_voxels negative_voxels leaf_nodes grid_bytes levelset_ms prep_ms prep_bytes bits_ms bit_volume_bytes render_median_ms render_min_ms render_max_ms hit_pixels cells_visited transverse_tested transverse_cells blocks_visited bit_blocks_examined peak_rss_levelset_mb peak_rss_mb rss_render_mb image_hash"
echo "round,mode,n,threads,traversal,$(echo $KEYS | tr ' ' ','),load" > "$OUT"
for r in $(seq 1 "$ROUNDS"); do
  for threads in 1 2; do
    for trav in plain blocks; do
      for cfg in "dense 256" "sparse 1024"; do
        set -- $cfg
        png=""
        [ "$r" = 1 ] && png="$IMG/$1_$2_${trav}_t$threads.png"
        line=$(nice -n 19 build/bin/bench_dsr_sparse "$1" "$2" "$threads" "$trav" "$FRAMES" $png)
        row="$r,$1,$2,$threads,$trav"
        for k in $KEYS; do row="$row,$(echo "$line" | sed -n "s/.* $k=\([^ ]*\).*/\1/p")"; done
        echo "$row,$(cut -d' ' -f1 /proc/loadavg)" >> "$OUT"
        tail -1 "$OUT"
      done
    done
  done
done
line=$(nice -n 19 build/bin/bench_dsr_sparse dense 1024 1 blocks "$FRAMES")
row="ref,dense,1024,1,blocks"
for k in $KEYS; do row="$row,$(echo "$line" | sed -n "s/.* $k=\([^ ]*\).*/\1/p")"; done
echo "$row,$(cut -d' ' -f1 /proc/loadavg)" >> "$OUT"
tail -1 "$OUT"
