#!/usr/bin/env bash
# Contour stack to surface on the sphere phantom, voxlab against VTK's
# vtkVoxelContoursToSurfaceFilter on the same stack and grid, one thread, in alternating rounds
# (results/bench/contour_vtk_rounds.csv): per round VTK's filter + weld (median of 9,
# experiments/compare/vtk_contours.py), then voxlab's contour.field + iso.marching_cubes (median of
# 9 repetitions after 2 warm-ups, configs/compare/contour_speed.yaml), with the 1-minute load.
# Needs the stack (bash experiments/compare/contour_vtk.sh writes it) and the vtk wheel in a venv.
# Usage: bash experiments/bench/contour_vtk_rounds.sh [ROUNDS]   (from the repository root, after a build)
set -euo pipefail
cd "$(dirname "$0")/../.."
ROUNDS=${1:-5}
PY=${VTK_PYTHON:-/tmp/vtkvenv/bin/python}
VOXLAB=${VOXLAB_BIN:-build/bin/voxlab}  # another build, to measure a change against its parent
STACK=results/compare/contours/stacks/sphere.contours
OUT=${VOXLAB_BENCH_OUT:-results/bench/contour_vtk_rounds.csv}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
echo "round,vtk_ms,vtk_triangles,voxlab_ms,voxlab_triangles,vtk_over_voxlab,load" > "$OUT"
for r in $(seq 1 "$ROUNDS"); do
  line=$("$PY" experiments/compare/vtk_contours.py "$STACK" "$TMP/vtk.ply" --spacing 1 --repeats 9 | tail -1)
  vtk_ms=$(echo "$line" | sed -n 's/.* \([0-9.]*\) ms .*/\1/p')
  vtk_tri=$(echo "$line" | sed -n 's/.*: \([0-9]*\) triangles.*/\1/p')
  "$VOXLAB" run --no-progress --threads 1 configs/compare/contour_speed.yaml --out "$TMP/run$r" > /dev/null
  read -r vox_ms vox_tri < <(python3 - "$TMP/run$r/runs.csv" <<'PY'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
print(round(statistics.median(float(r["field.time_ms"]) + float(r["mc.time_ms"]) for r in rows), 3), rows[0]["mc.triangles"])
PY
)
  ratio=$(python3 -c "print(round($vtk_ms / $vox_ms, 3))")
  echo "$r,$vtk_ms,$vtk_tri,$vox_ms,$vox_tri,$ratio,$(cut -d' ' -f1 /proc/loadavg)" >> "$OUT"
done
cat "$OUT"
