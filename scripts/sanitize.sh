#!/usr/bin/env bash
# The checking build: clang with ASan + UBSan (undefined behaviour is fatal), then
#   scripts/sanitize.sh --quick [SECONDS]   (CI) builds the voxlab binary and the reader fuzz
#       targets only, runs every case of the bad-input corpus (tests/corpus/cases.tsv) through the
#       sanitized binary, and fuzzes each reader for SECONDS (default 15).
#   scripts/sanitize.sh [SECONDS]           also builds the unit tests and runs the bad-input,
#       reader, config and driver-basics suites under the sanitizers, then the fuzz run (with
#       fuzz_config). The whole suite: ctest --preset sanitize.
set -euo pipefail
cd "$(dirname "$0")/.."
QUICK=0
if [ "${1:-}" = "--quick" ]; then QUICK=1; shift; fi
SECONDS_PER_TARGET=${1:-15}
LAUNCHER=()
command -v ccache > /dev/null && LAUNCHER=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake --preset sanitize "${LAUNCHER[@]}" > /dev/null
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
READERS=(fuzz_nrrd fuzz_nifti fuzz_raw fuzz_mesh fuzz_contours fuzz_rtstruct fuzz_vdb)
if [ $QUICK -eq 1 ]; then
  cmake --build build-sanitize -j "$(nproc)" --target voxlab "${READERS[@]}"
  bash tests/corpus/run_all.sh build-sanitize/bin/voxlab
  FUZZ_SEED=1 FUZZ_ONLY="nrrd nifti raw mesh contours rtstruct vdb" bash scripts/fuzz.sh "$SECONDS_PER_TARGET"
  exit 0
fi
cmake --build build-sanitize -j "$(nproc)"
SUBSET='Corpus|Hostile|VolumeLimits|Messages|MeshImport|SlicePlanes|ReadOptions|Nrrd|Nifti|Raw|Vdb|Config|Mesh\.|ContourFile'
ctest --preset sanitize -R "$SUBSET" -j "$(nproc)"
bash scripts/fuzz.sh "$SECONDS_PER_TARGET"
