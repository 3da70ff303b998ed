#!/usr/bin/env bash
# Runs the libFuzzer targets of the sanitize build (cmake --preset sanitize; cmake --build
# build-sanitize), each seeded from the shared data, the shipped configs and the bad-input corpus.
#   scripts/fuzz.sh [SECONDS]        bounded run: SECONDS per target (default 20; CI uses this)
#   scripts/fuzz.sh --runs N         N executions per target (the one-off 1M run: --runs 1000000)
# Findings (crash-*, leak-*, timeout-*, oom-*) land in build-sanitize/fuzz/<target>/ and fail the
# script. Each target is bounded per input too: 10 s and 2 GB RSS. FUZZ_ONLY="nrrd vdb" picks targets.
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=build-sanitize/bin
MODE=(-max_total_time="${1:-20}")
if [ "${1:-}" = "--runs" ]; then MODE=(-runs="${2:?--runs needs a count}"); fi
# FUZZ_SEED fixes libFuzzer's mutation sequence (CI: the same inputs, in the same order, on every
# run, so a bounded run there replays what was run here instead of drawing new ones); 0 = random.
MODE+=(-seed="${FUZZ_SEED:-0}")
DATA=../shared/data
read -r -a TARGETS <<< "${FUZZ_ONLY:-nrrd nifti raw mesh contours rtstruct vdb config}"
for t in "${TARGETS[@]}"; do
  [ -x "$BIN/fuzz_$t" ] || { echo "fuzz.sh: $BIN/fuzz_$t missing: build the sanitize preset first"; exit 2; }
done
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"

seed() {  # seed <target> <files...>: copies the existing ones into the target's seed folder
  local dir=build-sanitize/fuzz/$1/seeds
  shift
  mkdir -p "$dir"
  for f in "$@"; do [ -f "$f" ] && head -c 65536 "$f" > "$dir/$(basename "$f")"; done
  return 0
}
prefixed() {  # prefixed <target> <prefix-bytes-printf> <files...>: seeds with a layout prefix
  local t=$1 pre=$2 dir=build-sanitize/fuzz/$1/seeds
  shift 2
  mkdir -p "$dir"
  for f in "$@"; do [ -f "$f" ] && { printf "$pre"; head -c 65536 "$f"; } > "$dir/p_$(basename "$f")"; done
  return 0
}

seed nrrd tests/fuzz/regressions/nrrd_* tests/corpus/data/nrrd_* $DATA/volumes/headsq/quarter.nhdr $DATA/volumes/neghip.nrrd
seed nifti tests/corpus/data/nifti_* $DATA/volumes/mni152_t1.nii.gz
prefixed raw '\x10\x03\x01\x00\x01\x00\x04\x00' tests/corpus/data/raw_8bytes.raw $DATA/volumes/cthead/CThead.1
prefixed mesh '\x01' $DATA/meshes/3torus.off $DATA/meshes/cow.off tests/corpus/data/mesh_bad_index.off
prefixed mesh '\x00' tests/corpus/data/mesh_inf_vertex.ply tests/fuzz/regressions/mesh_*.ply
prefixed mesh '\x02' $DATA/meshes/bunny_lowres.obj
seed contours results/compare/contours/stacks/*.contours tests/corpus/data/contours_garbage.contours
seed rtstruct $DATA/contours/rtstruct_small.dcm tests/corpus/data/rtstruct_garbage.dcm
seed vdb tests/corpus/data/vdb_garbage.vdb tests/fuzz/regressions/vdb_* results/*/*/*.vdb
seed config configs/examples/*.yaml tests/configs/*.yaml tests/corpus/cases/*.yaml

status=0
for t in "${TARGETS[@]}"; do
  dir=build-sanitize/fuzz/$t
  mkdir -p "$dir/corpus"
  echo "fuzz.sh: fuzz_$t ${MODE[*]}"
  # Text meshes parse at about 5 us per byte under ASan (OpenMesh's stream extraction): inputs of
  # 64 KB run 25 per second, so the mesh target mutates inputs of at most 8 KB (the parsers' states
  # are all reachable in a few lines; counts beyond the file are the corpus's cases).
  max_len=65536
  [ "$t" = mesh ] && max_len=8192
  if ! (cd "$dir" && "../../bin/fuzz_$t" corpus seeds "${MODE[@]}" -max_len=$max_len -timeout=10 -rss_limit_mb=2048 \
        -print_final_stats=1 > log.txt 2>&1); then
    echo "fuzz.sh: fuzz_$t FAILED (see $dir/log.txt)"; tail -40 "$dir/log.txt"; status=1
  fi
  grep -aE "^stat::number_of_executed_units|^stat::peak_rss_mb|Done [0-9]+ runs" "$dir/log.txt" | sed "s/^/  fuzz_$t: /" || true
done
exit $status
