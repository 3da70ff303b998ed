#!/usr/bin/env bash
# The checking build: ASan + UBSan (undefined behaviour fatal) with clang, then
#   - the hostile-input tests and the bad-input corpus (tests/corpus/cases.tsv) under sanitizers,
#   - a quick subset of the rest of the unit tests (readers, config, driver basics),
#   - a bounded libFuzzer run of every reader (scripts/fuzz.sh, SECONDS per target).
# The whole suite under sanitizers: ctest --preset sanitize (about 3x the Release time).
#   scripts/sanitize.sh [SECONDS]   (default 15)
set -euo pipefail
cd "$(dirname "$0")/.."
LAUNCHER=()
command -v ccache > /dev/null && LAUNCHER=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake --preset sanitize "${LAUNCHER[@]}" > /dev/null
cmake --build build-sanitize -j "$(nproc)"
# Quick subset: everything about bad input, plus the readers' and config loader's own suites.
SUBSET='Corpus|Hostile|VolumeLimits|Messages|MeshImport|SlicePlanes|ReadOptions|Nrrd|Nifti|Raw|Vdb|Config|Mesh\.|ContourFile'
ctest --preset sanitize -R "$SUBSET" -j "$(nproc)"
bash scripts/fuzz.sh "${1:-15}"
