#!/usr/bin/env bash
# Isosurface of a sparse narrow-band level set: voxlab's sparseExtract (iso.fast on a sparse
# input) against openvdb::tools::volumeToMesh on the same grid (the closed bunny_lowres.obj by
# meshToLevelSet, half width 3, N = 512 and 1024 voxels along the longest side; bunny.ply has
# holes, through which meshToLevelSet's sign leaks), 1 and 2 threads, in alternating rounds
# (results/bench/iso_sparse.csv), then each method's peak RSS in a process of its own
# (results/bench/iso_sparse_rss.csv), with the 1-minute load average of each line.
# Usage: bash experiments/bench/iso_sparse.sh [ROUNDS]   (from the repository root, after a build;
# the grids are written once to ${VOXLAB_BENCH_TMP:-/tmp}/bunny_ls_N.vdb)
set -euo pipefail
cd "$(dirname "$0")/../.."
ROUNDS=${1:-7}
TMP=${VOXLAB_BENCH_TMP:-/tmp}
OUT=${VOXLAB_BENCH_OUT:-results/bench/iso_sparse.csv}
RSS=${OUT%.csv}_rss.csv
BIN=build/bin/bench_iso_sparse
val() { echo "$1" | sed -n "s/.*$2=\([^ ]*\).*/\1/p"; }
echo "n,threads,round,method,ms,triangles,vertices,load" > "$OUT"
echo "n,threads,method,ms,triangles,rss_before_mb,peak_rss_mb,load" > "$RSS"
for n in 512 1024; do
  grid="$TMP/bunny_ls_$n.vdb"
  [ -s "$grid" ] || nice -n 19 "$BIN" make bunny_lowres.obj "$n" "$grid" | tee "$TMP/bunny_ls_$n.txt"
  for t in 1 2; do
    nice -n 19 "$BIN" time "$grid" "$ROUNDS" "$t" | while read -r line; do
      echo "$n,$t,$(val "$line" round),$(val "$line" method),$(val "$line" ms),$(val "$line" triangles),$(val "$line" vertices),$(cut -d' ' -f1 /proc/loadavg)" >> "$OUT"
    done
    for m in ours vdb; do
      line=$(nice -n 19 "$BIN" rss "$grid" "$m" "$t")
      echo "$n,$t,$(val "$line" method),$(val "$line" ms),$(val "$line" triangles),$(val "$line" rss_before_mb),$(val "$line" peak_rss_mb),$(cut -d' ' -f1 /proc/loadavg)" >> "$RSS"
    done
  done
done
cat "$OUT" "$RSS"
