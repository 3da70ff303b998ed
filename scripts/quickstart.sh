#!/usr/bin/env bash
# One command from a fresh Debian 12 machine (as root): install the packages, build, and run the
# default experiment on embedded procedural data (about a minute, most of it the build).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
# runs/ is untracked (.gitignore): the checkout stays clean, so later runs record a clean revision.
build/bin/voxlab run configs/examples/procedural.yaml --out runs/examples/procedural "$@"
echo "voxlab: results in $(pwd)/runs/examples/procedural/ — index.html (open it in a browser), summary.csv, runs.csv, chart.png, images/"
