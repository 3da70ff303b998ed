#!/usr/bin/env bash
# Regenerates the committed thesis results (results/thesis/<experiment>/): every config in
# configs/thesis/, full size, on this machine. Needs ../shared/data. Run on an otherwise idle
# machine: the timing columns are what these runs are for.
#   bash scripts/regenerate-thesis.sh                 # all
#   bash scripts/regenerate-thesis.sh table_2_4       # one (config name without .yaml)
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/bin/voxlab ] || bash scripts/build.sh
names=("$@")
if [ ${#names[@]} -eq 0 ]; then
  for c in configs/thesis/*.yaml; do names+=("$(basename "$c" .yaml)"); done
fi
for n in "${names[@]}"; do
  echo "== $n"
  # Files other scripts write into a result folder survive its rerun (rerun those scripts to
  # refresh them): topology's scikit-image comparison needs its own venv.
  keep=()
  case "$n" in topology) keep=(skimage_lewiner.md) ;; esac
  saved=$(mktemp -d)
  for f in "${keep[@]}"; do if [ -f "results/thesis/$n/$f" ]; then cp "results/thesis/$n/$f" "$saved/"; fi; done
  rm -rf "results/thesis/$n"
  build/bin/voxlab run "configs/thesis/$n.yaml" --no-progress --out "results/thesis/$n"
  for f in "${keep[@]}"; do if [ -f "$saved/$f" ]; then cp "$saved/$f" "results/thesis/$n/"; fi; done
  rm -rf "$saved"
  case "$n" in  # image sequences: keep the documented subset of frames and a contact strip
    soft_droplets|soft_particles|soft_blob_params) python3 experiments/gen/soft_contact_strip.py "$n" --prune ;;
  esac
done
