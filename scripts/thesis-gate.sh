#!/usr/bin/env bash
# The thesis regression gate: runs the quick variant of every configs/thesis config and compares
# it with the committed quick reference (results/quick/thesis/<name>/) using `voxlab compare`, so
# a change that alters a thesis number (a counter or metric) fails with the drift table.
# Timings are reported as ratios, never as failures.
#   bash scripts/thesis-gate.sh             # check every config (CI)
#   bash scripts/thesis-gate.sh --update    # rewrite the reference; commit it with the change that explains it
#   bash scripts/thesis-gate.sh table_2_4   # only these configs (names without .yaml)
set -euo pipefail
cd "$(dirname "$0")/.."
update=0
names=()
for a in "$@"; do
  case "$a" in
    --update) update=1 ;;
    *) names+=("$a") ;;
  esac
done
if [ ${#names[@]} -eq 0 ]; then
  for c in configs/thesis/*.yaml; do names+=("$(basename "$c" .yaml)"); done
fi
out=build/thesis-gate
ref=results/quick/thesis
mkdir -p "$out"
failed=()
for n in "${names[@]}"; do
  c="configs/thesis/$n.yaml"
  if grep -q 'shared/data' "$c" && [ ! -d ../shared/data ]; then
    echo "thesis-gate: $n: ../shared/data not found: skipped"
    continue
  fi
  rm -rf "${out:?}/$n"
  extra=()
  case "$n" in  # files a config writes beside its committed results go to the gate's folder instead
    fig_5_7b) extra=(--set "vox.vdb=$out/$n/bunny_in_cthead.vdb") ;;
  esac
  start=$(date +%s)
  if ! build/bin/voxlab run --quick --no-progress "$c" --out "$out/$n" "${extra[@]}" > "$out/$n.log" 2>&1; then
    echo "thesis-gate: $n: the quick run failed:"; cat "$out/$n.log"; failed+=("$n"); continue
  fi
  secs=$(( $(date +%s) - start ))
  if [ "$update" -eq 1 ]; then
    mkdir -p "$ref/$n"
    cp "$out/$n/summary.csv" "$out/$n/config.yaml" "$out/$n/resolved.yaml" "$ref/$n/"
    echo "thesis-gate: $n: reference updated (${secs}s)"
  elif [ ! -d "$ref/$n" ]; then
    echo "thesis-gate: $n: no reference in $ref/$n (run with --update)"; failed+=("$n")
  elif build/bin/voxlab compare "$ref/$n" "$out/$n" --md "$out/$n.compare.md" --csv "$out/$n.compare.csv" > /dev/null; then
    echo "thesis-gate: $n: no drift (${secs}s)"
  else
    echo "thesis-gate: $n: DRIFT against $ref/$n (${secs}s):"; sed -n '1,/^## Timings/p' "$out/$n.compare.md" | sed '$d'
    failed+=("$n")
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "thesis-gate: FAILED: ${failed[*]} (full reports: $out/<name>.compare.md / .csv)"; exit 1
fi
echo "thesis-gate: ok"
