#!/usr/bin/env bash
# Runs one bad-input corpus case (a row of cases.tsv) through a voxlab binary in its own process
# and checks its exit status and message; prints one line, exits 0 when the case holds.
#   tests/corpus/run_case.sh VOXLAB_BINARY CASE      (all cases: tests/corpus/run_all.sh VOXLAB_BINARY)
set -uo pipefail
BIN=$1 CASE=$2
HERE=$(cd "$(dirname "$0")" && pwd)
row=$(grep -v '^#' "$HERE/cases.tsv" | awk -F'\t' -v c="$CASE" '$1 == c')
[ -n "$row" ] || { echo "FAIL $CASE: no such case in cases.tsv"; exit 1; }
IFS=$'\t' read -r name command want msg <<< "$row"
dir=$(mktemp -d "${TMPDIR:-/tmp}/voxlab_corpus_${CASE}_XXXXXX")
trap 'rm -rf "$dir"' EXIT
sed "s#@DATA@#$HERE/data#g" "$HERE/cases/$CASE.yaml" > "$dir/c.yaml"
read -r sub rest <<< "$command"
extra=()
[ "$sub" = run ] && extra=(--no-progress --threads 1 --out "$dir/out")
# A hang is killed after 120 s (exit 137), a crash exits 134/139: neither matches a table status.
timeout -s KILL 120 "$BIN" "$sub" "$dir/c.yaml" "${extra[@]}" $rest > "$dir/stdout" 2> "$dir/stderr"
rc=$?
found=no
{ grep -qF -- "$msg" "$dir/stderr" || grep -qF -- "$msg" "$dir/out/runs.csv" 2> /dev/null; } && found=yes
bytes=$(wc -c < "$dir/stderr")
if [ "$rc" = "$want" ] && [ $found = yes ] && [ "$bytes" -lt 8000 ]; then
  echo "pass $CASE (exit $rc)"
  exit 0
fi
echo "FAIL $CASE: exit $rc (want $want), message found: $found, stderr $bytes bytes"
echo "  expected: $msg"
echo "  stderr: $(head -c 1500 "$dir/stderr")"
[ -f "$dir/out/runs.csv" ] && echo "  runs.csv: $(head -c 1500 "$dir/out/runs.csv")"
exit 1
