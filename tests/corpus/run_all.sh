#!/usr/bin/env bash
# Runs every case of the bad-input corpus through a voxlab binary (e.g. the sanitizer build's).
#   tests/corpus/run_all.sh VOXLAB_BINARY
set -uo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
fails=0 n=0
for c in $(grep -v '^#' "$HERE/cases.tsv" | cut -f1); do
  n=$((n + 1))
  bash "$HERE/run_case.sh" "$1" "$c" || fails=$((fails + 1))
done
echo "corpus: $((n - fails))/$n cases hold"
[ $fails -eq 0 ]
