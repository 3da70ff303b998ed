#!/usr/bin/env bash
# vr.fast of two builds side by side, in alternating rounds: each round runs bench_volren's vr.fast
# frames (CThead at the VTK comparison's view 90,0,0 with epsilon 0, VTK's 255/32767 and 0.01,
# and at the oblique view with epsilon 0 and 0.1; one and two threads) first with build A, then
# with build B, one process each, and records every frame's mean time, its samples and shaded
# samples (which must agree between the builds: the images are the same) and the 1-minute load.
# Without reference renders (VOXLAB_BENCH_NO_RMSE=1), so a process spends its time on the frames.
# Usage (from the repository root):
#   git worktree add /tmp/base <commit> && cmake -S /tmp/base -B /tmp/base/build -G Ninja \
#     -DCMAKE_BUILD_TYPE=Release -DVOXLAB_BUILD_TESTS=OFF && ninja -C /tmp/base/build bench_volren
#   VOXLAB_BIN_A=/tmp/base/build/bin/bench_volren bash experiments/bench/vr_fast_ab.sh [ROUNDS]
#   VOXLAB_BIN_B (default build/bin/bench_volren), VOXLAB_BENCH_OUT (default
#   results/bench/vr_fast_ab.csv), VR_AB_THREADS (default "1 2"); VOXLAB_ENV_A / VOXLAB_ENV_B:
#   environment settings for one side, e.g. one binary with VOXLAB_ENV_A=VOXLAB_FAST_LANES=8
#   VOXLAB_ENV_B=VOXLAB_FAST_LANES=16 (8- against 16-lane packets).
set -euo pipefail
cd "$(dirname "$0")/../.."
ROUNDS=${1:-5}
A=${VOXLAB_BIN_A:?set VOXLAB_BIN_A to bench_volren of the base build}
B=${VOXLAB_BIN_B:-build/bin/bench_volren}
OUT=${VOXLAB_BENCH_OUT:-results/bench/vr_fast_ab.csv}
THREADS=${VR_AB_THREADS:-1 2}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
alt=$(echo "$THREADS" | tr ' ' '|')
filter="^(Compare/voxlab/fast/eps:(0|vtk|0.01)|CThead/fast/eps:(0|0.1))/threads:($alt)/"
echo "round,build,benchmark,ms,samples,shaded,load" > "$OUT"
for r in $(seq 1 "$ROUNDS"); do
  for side in A B; do
    bin=$A
    envs=${VOXLAB_ENV_A:-}
    if [ "$side" = B ]; then bin=$B; envs=${VOXLAB_ENV_B:-}; fi
    load=$(cut -d' ' -f1 /proc/loadavg)
    env $envs VOXLAB_BENCH_NO_RMSE=1 VOXLAB_COMPARE_DIR="$TMP" "$bin" --benchmark_filter="$filter" --benchmark_min_time=1 \
      --benchmark_out="$TMP/r.json" --benchmark_out_format=json > /dev/null 2> "$TMP/err" || { cat "$TMP/err"; exit 1; }
    python3 - "$TMP/r.json" "$r" "$side" "$load" >> "$OUT" <<'PY'
import json, sys
for b in json.load(open(sys.argv[1]))["benchmarks"]:
    if b.get("error_occurred"):
        sys.exit(b["name"] + ": " + b.get("error_message", ""))
    print("%s,%s,%s,%.3f,%d,%d,%s" % (sys.argv[2], sys.argv[3], b["name"].replace("/real_time", ""), b["real_time"],
                                      b.get("samples", 0), b.get("shaded", 0), sys.argv[4]))
PY
  done
done
python3 - "$OUT" <<'PY'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
names = sorted({r["benchmark"] for r in rows})
print("benchmark | B time / A time, median of the rounds' ratios (min-max) | A ms | B ms | same counters")
for n in names:
    a = {r["round"]: r for r in rows if r["benchmark"] == n and r["build"] == "A"}
    b = {r["round"]: r for r in rows if r["benchmark"] == n and r["build"] == "B"}
    ks = sorted(set(a) & set(b))
    if not ks:
        print("%s | only in build %s" % (n, "A" if a else "B"))
        continue
    q = [float(b[k]["ms"]) / float(a[k]["ms"]) for k in ks]
    same = all(a[k]["samples"] == b[k]["samples"] and a[k]["shaded"] == b[k]["shaded"] for k in ks)
    print("%s | %.3f (%.3f-%.3f) | %.1f | %.1f | %s" % (n, statistics.median(q), min(q), max(q),
          statistics.median(float(a[k]["ms"]) for k in ks), statistics.median(float(b[k]["ms"]) for k in ks), same))
PY
