#!/usr/bin/env bash
# iso.fast (isosurface::fastExtract) and iso.mc33 against VTK's vtkFlyingEdges3D, in one process on the same
# samples with in-process timers on both sides (experiments/bench/bench_isosurface.cpp), in
# alternating rounds: each round runs, per case and thread count, both extractors in one
# bench_isosurface process with Google Benchmark's random interleaving (REPS repetitions of each,
# min_time 0.3 s), and records both medians, both minima, the ratio of the medians and the
# 1-minute load. Cases: CThead (uint16, tau 400), the same head as int16 Hounsfield units (tau
# 300 HU), the 512^3 float hydrogen field (tau 0.05). The output counts (triangles, vertices) of
# both sides are in the CSV too: they must agree.
# Needs a build with VTK: cmake -S . -B build-bench -G Ninja -DCMAKE_BUILD_TYPE=Release \
#   -DVOXLAB_WITH_VTK=ON -DVOXLAB_BUILD_TESTS=OFF && ninja -C build-bench bench_isosurface
# Usage: bash experiments/bench/iso_vtk_rounds.sh [ROUNDS] [REPS]   (from the repository root)
#   ISO_CASES="CThead ctHU field" ISO_THREADS="1 2" ISO_METHODS="fastExtract mc33 vtkFlyingEdges3D"
#   select subsets; VOXLAB_BENCH_OUT names the CSV (default results/bench/iso_vtk_rounds.csv).
set -euo pipefail
cd "$(dirname "$0")/../.."
ROUNDS=${1:-5}
REPS=${2:-5}
BIN=${BENCH_BIN:-build-bench/bin/bench_isosurface}
OUT=${VOXLAB_BENCH_OUT:-results/bench/iso_vtk_rounds.csv}
CASES=${ISO_CASES:-CThead ctHU field}
THREADS=${ISO_THREADS:-1 2}
METHODS=${ISO_METHODS:-fastExtract mc33 vtkFlyingEdges3D}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
echo "round,case,threads,method,median_ms,min_ms,triangles,vertices,load" > "$OUT"
alt=$(echo "$METHODS" | tr ' ' '|')
for r in $(seq 1 "$ROUNDS"); do
  for c in $CASES; do
    for t in $THREADS; do
      if [ "$c" = field ]; then filter="^field/($alt)/n:512/threads:$t/"; else filter="^$c/($alt)/threads:$t/"; fi
      load=$(cut -d' ' -f1 /proc/loadavg)
      "$BIN" --benchmark_filter="$filter" --benchmark_enable_random_interleaving=true \
        --benchmark_repetitions="$REPS" --benchmark_min_time=0.3 \
        --benchmark_out="$TMP/r.json" --benchmark_out_format=json > /dev/null 2> "$TMP/err" || { cat "$TMP/err"; exit 1; }
      python3 - "$TMP/r.json" "$r" "$c" "$t" "$load" >> "$OUT" <<'PY'
import json, statistics, sys
doc = json.load(open(sys.argv[1]))
runs = {}
for b in doc["benchmarks"]:
    if b.get("run_type") != "iteration" or b.get("error_occurred"):
        continue
    m = b["name"].split("/")[1]
    runs.setdefault(m, []).append(b)
for m in sorted(runs):
    t = [b["real_time"] for b in runs[m]]
    b = runs[m][0]
    print("%s,%s,%s,%s,%.3f,%.3f,%d,%d,%s" % (sys.argv[2], sys.argv[3], sys.argv[4], m, statistics.median(t), min(t),
                                           b.get("triangles", 0), b.get("vertices", 0), sys.argv[5]))
PY
    done
  done
done
python3 - "$OUT" <<'PY'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
keys = sorted({(r["case"], r["threads"]) for r in rows})
methods = sorted({r["method"] for r in rows} - {"vtkFlyingEdges3D"})
print("case threads method | time / VTK time, median over rounds (min-max) | ms | VTK ms | rounds")
for c, t in keys:
    for m in methods:
        ratios, vox, vtk = [], [], []
        for rd in sorted({r["round"] for r in rows}):
            d = {r["method"]: float(r["median_ms"]) for r in rows if r["case"] == c and r["threads"] == t and r["round"] == rd}
            if m in d and "vtkFlyingEdges3D" in d:
                ratios.append(d[m] / d["vtkFlyingEdges3D"])
                vox.append(d[m])
                vtk.append(d["vtkFlyingEdges3D"])
        if ratios:
            print("%s %s %s | %.3f (%.3f-%.3f) | %.1f | %.1f | %d" % (c, t, m, statistics.median(ratios), min(ratios),
                                                              max(ratios), statistics.median(vox), statistics.median(vtk), len(ratios)))
# Each extractor's own two-thread speed-up, per round.
for c in sorted({r["case"] for r in rows}):
    for m in methods + ["vtkFlyingEdges3D"]:
        sp = []
        for rd in sorted({r["round"] for r in rows}):
            d = {r["threads"]: float(r["median_ms"]) for r in rows if r["case"] == c and r["method"] == m and r["round"] == rd}
            if "1" in d and "2" in d:
                sp.append(d["1"] / d["2"])
        if sp:
            print("%s %s: 1 -> 2 threads %.2fx (%.2f-%.2f)" % (c, m, statistics.median(sp), min(sp), max(sp)))
PY
