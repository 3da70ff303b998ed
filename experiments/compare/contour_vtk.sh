#!/usr/bin/env bash
# voxlab's contour reconstruction against VTK's vtkVoxelContoursToSurfaceFilter on the same stacks.
# Needs the vtk wheel in a venv (python3 -m venv /tmp/vtkvenv && /tmp/vtkvenv/bin/pip install vtk).
# Writes results/compare/contours/{stacks,vtk}/ and results/compare/contour_vtk/ (table contour_vtk.md).
set -euo pipefail
cd "$(dirname "$0")/../.."
PY=${VTK_PYTHON:-/tmp/vtkvenv/bin/python}
mkdir -p results/compare/contours/stacks results/compare/contours/vtk
build/bin/voxlab run --no-progress configs/compare/contour_stacks.yaml --out build/contour_stacks
"$PY" experiments/compare/vtk_contours.py --batch results/compare/contours/stacks results/compare/contours/vtk --spacing 1 --repeats 5
build/bin/voxlab run --no-progress configs/compare/contour_vtk.yaml --out results/compare/contour_vtk
