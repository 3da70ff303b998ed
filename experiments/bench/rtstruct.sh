#!/usr/bin/env bash
# RT Structure Set loading (committed in results/bench/RESULTS_rtstruct.md): the clinical-size test
# structure set of experiments/bench/rtstruct_writer.h (ten ROIs, one empty, "Body" 104 contours
# of 500 points = 52,000 points; 1.47 MB) read
#   1. by readRtStruct alone (build/bin/bench_rtstruct: wall time of the reader, whole file parsed);
#   2. as the contour.rtstruct stage in a voxlab run, with validate true and false (runs.csv
#      <label>.time_ms);
# in alternating rounds under nice -n 19, with the 1-minute load average per round. BEFORE=path
# to another build's voxlab (e.g. main's, before a change) adds its stage times to each round.
# Usage: bash experiments/bench/rtstruct.sh [ROUNDS]   (from the repository root, after a build)
set -euo pipefail
cd "$(dirname "$0")/../.."
ROUNDS=${1:-3}
OUT=${VOXLAB_BENCH_OUT:-results/bench/rtstruct.csv}
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
DCM=$WORK/ten_rois.dcm
build/bin/bench_rtstruct "$DCM" > /dev/null  # writes the file
cat > "$WORK/rt.yaml" <<YAML
experiment: rtstruct_load
datasets:
  rt: {stage: contour.rtstruct, params: {path: $DCM, roi: Body, validate: true}}
steps:
  - {label: raw, stage: contour.rtstruct, params: {path: $DCM, roi: Body, validate: false}}
YAML
load() { cut -d' ' -f1 /proc/loadavg; }
stage_ms() {  # voxlab binary -> "validated_ms raw_ms"
  rm -rf "$WORK/out"
  nice -n 19 "$1" run "$WORK/rt.yaml" --out "$WORK/out" --no-progress > /dev/null
  python3 - "$WORK/out/runs.csv" <<'PY'
import csv, sys
r = next(csv.DictReader(open(sys.argv[1])))
assert r["status"] == "ok" and r["source.points"] == "52000" and r["raw.points"] == "52000", r
print(r["source.time_ms"], r["raw.time_ms"])
PY
}
echo "round,build,reader_ms,stage_validate_ms,stage_raw_ms,load" > "$OUT"
for r in $(seq 1 "$ROUNDS"); do
  if [ -n "${BEFORE:-}" ]; then
    read -r v w < <(stage_ms "$BEFORE")
    echo "$r,before,,$v,$w,$(load)" >> "$OUT"
  fi
  reader=$(nice -n 19 build/bin/bench_rtstruct "$DCM" | sed 's/.*load_ms=\([0-9.]*\).*/\1/')
  read -r v w < <(stage_ms build/bin/voxlab)
  echo "$r,this,$reader,$v,$w,$(load)" >> "$OUT"
done
cat "$OUT"
