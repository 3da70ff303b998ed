#!/usr/bin/env bash
# Scale-out measurements (committed in results/bench/scaleout/):
#  1. driver overhead per point at 100, 1,000 and 10,000 points of a procedural sweep (one tiny
#     marching-cubes point each): wall time of the run minus the points' own total_ms, per point;
#     and the in-loop overhead between points from the rows' start times;
#  2. a 24-point CThead sweep (configs/scaleout/cthead_24.yaml, --threads 1): one process against
#     `mpirun -n 2`, in alternating rounds, with the machine's load;
#  3. the build-heavy octree sweep (configs/scaleout/octree_builds.yaml): builds recorded by 1, 2
#     and 3 shards and by 2 and 3 ranks (must be 2 every time).
# Usage: bash experiments/bench/scaleout.sh [ROUNDS]   (from the repository root, after a build)
set -euo pipefail
cd "$(dirname "$0")/../.."
ROUNDS=${1:-3}
V=build/bin/voxlab
OUT=${VOXLAB_BENCH_OUT:-results/bench/scaleout}
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
MPIRUN="mpirun --allow-run-as-root --oversubscribe --bind-to none"
mkdir -p "$OUT"
now() { date +%s.%N; }
load() { cut -d' ' -f1 /proc/loadavg; }

# --- 1. per-point overhead -------------------------------------------------------------------
overhead_csv=$OUT/overhead.csv
echo "points,wall_s,sum_total_ms,overhead_ms_per_point,loop_overhead_ms_per_point,loop_overhead_median_ms,load" > "$overhead_csv"
for r in $(seq 1 "$ROUNDS"); do for n in 100 1000 10000; do
  cfg=$WORK/sweep_$n.yaml
  python3 - "$n" > "$cfg" <<'PY'
import sys
n = int(sys.argv[1])
vals = ", ".join(f"{0.9 * i / n - 0.45:.6f}" for i in range(n))
print(f"""experiment: scaleout/overhead_{n}
datasets:
  sphere: {{stage: source.sphere, params: {{dims: [8, 8, 8], radius: 3}}}}
steps:
  - {{stage: iso.marching_cubes, label: mc, params: {{threshold: 0}}}}
sweep:
  grid:
    mc.threshold: [{vals}]
repeats: 1
outputs: {{images: false}}""")
PY
  t0=$(now)
  $V run "$cfg" --threads 1 --no-progress --out "$WORK/o$n" >/dev/null
  t1=$(now)
  python3 - "$n" "$t0" "$t1" "$WORK/o$n/runs.csv" "$(load)" >> "$overhead_csv" <<'PY'
import csv, sys, datetime
n, t0, t1, path, load = int(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3]), sys.argv[4], sys.argv[5]
rows = list(csv.DictReader(open(path)))
assert len(rows) == n, (len(rows), n)
total = sum(float(r["total_ms"]) for r in rows)
wall = t1 - t0
by_start = sorted(rows, key=lambda r: r["started"])
ts = [datetime.datetime.strptime(r["started"], "%Y-%m-%dT%H:%M:%S.%fZ").timestamp() for r in by_start]
# Between points: the gap from one point's start to the next less the point's own total_ms.
gaps = sorted((ts[i + 1] - ts[i]) * 1000 - float(by_start[i]["total_ms"]) for i in range(n - 1))
loop = sum(gaps) / (n - 1)
print(f"{n},{wall:.3f},{total:.1f},{(wall * 1000 - total) / n:.4f},{loop:.4f},{gaps[len(gaps) // 2]:.4f},{load}")
PY
  rm -rf "$WORK/o$n"
done; done

# --- 2. MPI against one process on CThead ----------------------------------------------------
mpi_csv=$OUT/mpi_cthead24.csv
echo "round,mode,wall_s,load_before" > "$mpi_csv"
for r in $(seq 1 "$ROUNDS"); do
  for mode in single mpi2; do
    l=$(load)
    rm -rf "$WORK/c_$mode"
    t0=$(now)
    if [ $mode = single ]; then
      $V run configs/scaleout/cthead_24.yaml --threads 1 --no-progress --out "$WORK/c_$mode" >/dev/null
    else
      $MPIRUN -n 2 $V run configs/scaleout/cthead_24.yaml --threads 1 --no-progress --out "$WORK/c_$mode" >/dev/null
    fi
    t1=$(now)
    echo "$r,$mode,$(python3 -c "print(f'{$t1-$t0:.3f}')"),$l" >> "$mpi_csv"
  done
  # Same results either way (timings and provenance aside).
  python3 - "$WORK/c_single/runs.csv" "$WORK/c_mpi2/runs.csv" <<'PY'
import csv, sys
def stable(p):
    rows = list(csv.reader(open(p)))
    keep = [i for i, h in enumerate(rows[0]) if not h.endswith("_ms") and h not in ("host", "worker", "started")]
    return [[r[i] for i in keep] for r in rows]
assert stable(sys.argv[1]) == stable(sys.argv[2]), "MPI run differs from the single-process run"
PY
done

# --- 3. builds over shards and ranks ----------------------------------------------------------
builds_csv=$OUT/octree_builds.csv
echo "mode,count,builds,rows" > "$builds_csv"
builds() { sed -n 's/^  builds: //p' "$1/resolved.yaml"; }
rows() { python3 -c "import csv,sys; print(sum(1 for _ in csv.DictReader(open(sys.argv[1]))))" "$1/runs.csv"; }
for n in 1 2 3; do
  dirs=()
  for k in $(seq 0 $((n - 1))); do
    $V run configs/scaleout/octree_builds.yaml --shard "$k/$n" --threads 1 --no-progress --out "$WORK/s$n-$k" >/dev/null
    dirs+=("$WORK/s$n-$k")
  done
  $V merge --out "$WORK/m$n" "${dirs[@]}" >/dev/null
  echo "shards,$n,$(builds "$WORK/m$n"),$(rows "$WORK/m$n")" >> "$builds_csv"
done
for n in 2 3; do
  $MPIRUN -n $n $V run configs/scaleout/octree_builds.yaml --threads 1 --no-progress --out "$WORK/r$n" >/dev/null
  echo "ranks,$n,$(builds "$WORK/r$n"),$(rows "$WORK/r$n")" >> "$builds_csv"
done

{
  echo "# measured $(date -u +%Y-%m-%dT%H:%MZ) on $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), revision $(git rev-parse --short=12 HEAD)"
  echo "## overhead"; cat "$overhead_csv"
  echo "## mpi"; cat "$mpi_csv"
  echo "## builds"; cat "$builds_csv"
} > "$OUT/last_run.txt"
cat "$OUT/last_run.txt"
