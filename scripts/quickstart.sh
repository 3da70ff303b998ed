#!/usr/bin/env bash
# One command from a fresh Debian 12 machine (as root): install the packages, build, and run the
# default experiment on embedded procedural data (about a minute, most of it the build).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
build/bin/voxlab run configs/examples/procedural.yaml "$@"
echo "voxlab: results in $(pwd)/results/examples/procedural/ — summary.csv, runs.csv, chart.png, images/"
